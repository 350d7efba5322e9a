# Plots of docs/stability.md; `dir` is the folder of the series CSVs.
# Energy and constraint errors are different quantities (relative, m): each
# gets its own axis, one panel above the other, the legends outside.
set datafile separator ','
set terminal pngcairo size 900,760 font ',11'
set key outside right
set grid
set format y '10^{%L}'

set output 'energy_constraint.png'
set multiplot layout 2,1 title 'Bowl and double pendulum, endpoint scheme, dt = 1e-3 s'
set logscale y
set xlabel 't (s)'
set ylabel '|dE| (relative)'
plot dir.'/bowl_endpoint.csv' using 1:(abs($2)+1e-18) every 10 with lines lc 1 title 'bowl', \
     dir.'/double_pendulum.csv' using 1:(abs($2)+1e-18) with lines lc 2 title 'double pendulum'
set ylabel 'max |g| (m)'
plot dir.'/bowl_endpoint.csv' using 1:($3+1e-18) every 10 with lines lc 1 title 'bowl', \
     dir.'/double_pendulum.csv' using 1:($3+1e-18) with lines lc 2 title 'double pendulum'
unset multiplot

set output 'chain_energy_constraint.png'
set multiplot layout 2,1 title 'Falling chain, endpoint scheme, dt = 1e-3 s'
set ylabel '|dE| (relative)'
plot for [n in '10 50 200'] dir.'/chain_N'.n.'.csv' using 1:(abs($3)+1e-18) with lines title 'N = '.n
set ylabel 'max |g| (m)'
plot for [n in '10 50 200'] dir.'/chain_N'.n.'.csv' using 1:($4+1e-18) with lines title 'N = '.n
unset multiplot

set terminal pngcairo size 900,520 font ',11'
unset logscale y
set format y '%g'
set output 'chain_tip_speed.png'
set title 'Falling chain released horizontal: speed of the free end, dt = 1e-3 s'
set ylabel 'tip speed (m/s)'
plot for [n in '10 50 200'] dir.'/chain_N'.n.'.csv' using 1:2 with lines title 'N = '.n
