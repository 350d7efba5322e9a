# Plots of docs/stability.md; `dir` is the folder of the series CSVs.
set datafile separator ','
set terminal pngcairo size 900,520 font ',11'
set key top left
set grid
set logscale y
set format y '10^{%L}'

set output 'energy_constraint.png'
set title 'Energy and position-constraint error, endpoint scheme, dt = 1e-3 s'
set xlabel 't (s)'
set ylabel '|dE| (relative)  or  max |g|'
plot dir.'/bowl_endpoint.csv' using 1:(abs($2)+1e-18) every 10 with lines title 'bowl |dE|', \
     dir.'/bowl_endpoint.csv' using 1:($3+1e-18) every 10 with lines title 'bowl max |g| (m)', \
     dir.'/double_pendulum.csv' using 1:(abs($2)+1e-18) with lines title 'double pendulum |dE|', \
     dir.'/double_pendulum.csv' using 1:($3+1e-18) with lines title 'double pendulum max |g|'

set output 'chain_energy_constraint.png'
set title 'Falling chain: energy and position-constraint error, dt = 1e-3 s'
plot for [n in '10 50 200'] dir.'/chain_N'.n.'.csv' using 1:(abs($3)+1e-18) with lines title 'N = '.n.' |dE|', \
     for [n in '10 50 200'] dir.'/chain_N'.n.'.csv' using 1:($4+1e-18) with lines title 'N = '.n.' max |g|'

unset logscale y
set format y '%g'
set output 'chain_tip_speed.png'
set title 'Falling chain released horizontal: speed of the free end, dt = 1e-3 s'
set ylabel 'tip speed (m/s)'
plot for [n in '10 50 200'] dir.'/chain_N'.n.'.csv' using 1:2 with lines title 'N = '.n
