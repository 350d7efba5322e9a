# |dE| against time at one step size, one line per scheme.
set terminal pngcairo size 900,650 noenhanced
set output 'energy_vs_time.png'
set datafile separator ','
set logscale y
set format y '%.0e'
set grid
set key outside right
set xlabel 'time t (s)'
set ylabel '|dE| (relative energy change)'
set title 'S3_N10: energy change vs time at dt = 0.00125 s'
schemes = 'endpoint endpoint-o4 endpoint-o6 endpoint-o8 endpoint-reduced endpoint-o4-reduced endpoint-o6-reduced endpoint-o8-reduced midpoint'
colours = '#9400d3 #cc79a7 #882255 #332288 #c77dff #f4a6cf #c06080 #7f73c9 #009e73'
plot for [i=1:words(schemes)] 'energy_vs_time.csv' using 2:(strcol(1) eq word(schemes, i) ? (abs($3) > 1e-17 ? abs($3) : 1e-17) : NaN) with lines lc rgb word(colours, i) title word(schemes, i)
