# rms relative energy change against the step size, one line per scheme.
set terminal pngcairo size 900,650 noenhanced
set output 'energy_rms_vs_dt.png'
set logscale xy
set format y '%.0e'
set grid
set key outside right
set xlabel 'time step dt (s)'
set ylabel 'rms energy change dE (relative)'
set title 'S3_N50: rms energy change vs dt'
schemes = 'endpoint endpoint-o4 endpoint-o6 endpoint-o8 endpoint-reduced endpoint-o4-reduced endpoint-o6-reduced endpoint-o8-reduced'
colours = '#9400d3 #cc79a7 #882255 #332288 #c77dff #f4a6cf #c06080 #7f73c9'
plot for [i=1:words(schemes)] 'dt_sweeps.dat' index (i-1) using 1:8 with linespoints pt 7 lc rgb word(colours, i) title word(schemes, i)
