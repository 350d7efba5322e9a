# rms relative energy change against the step size, one line per scheme.
set terminal pngcairo size 900,650 noenhanced
set output 'energy_rms_vs_dt.png'
set datafile separator ','
set logscale xy
set format y '%.0e'
set grid
set key outside right
set xlabel 'time step dt (s)'
set ylabel 'rms energy change dE (relative)'
set title 'bowl: rms energy change vs dt'
schemes = 'endpoint midpoint implicit cvode cvode-bdf ida'
plot for [s in schemes] 'study.csv' using (strcol(2) eq s && strcol(4) eq '' ? $3 : NaN):8 with linespoints pt 7 title s
