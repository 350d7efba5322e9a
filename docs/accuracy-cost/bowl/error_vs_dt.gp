# Errors against the step size (SUNDIALS: output interval), with order lines.
set terminal pngcairo size 1400,640 noenhanced
set logscale xy
set format y '%.0e'
set format x '%.0e'
set grid
set key below horizontal
set output 'error_vs_dt.png'
set multiplot layout 1,3 title 'bowl: errors vs dt'
set xlabel 'time step dt (s)'
set ylabel 'max trajectory error over the run (relative)'
a = 6.531979e-07; h0 = 3.906250e-04
schemes = 'endpoint endpoint-o4 endpoint-o6 endpoint-o8 implicit'
colours = '#9400d3 #cc79a7 #882255 #332288 #56b4e9'
plot for [i=1:words(schemes)] 'dt_sweeps.dat' index (i-1) using 1:4 with linespoints pt 7 lc rgb word(colours, i) title word(schemes, i), a * (x / h0) with lines dt 2 lw 2 lc 'gray40' title 'order 1 (through endpoint)', a * (x / h0)**2 with lines dt 3 lw 2 lc 'black' title 'order 2'
set ylabel 'max |dE| (relative energy change)'
a = 6.108923e-08; h0 = 3.906250e-04
schemes = 'endpoint endpoint-o4 endpoint-o6 endpoint-o8 implicit'
colours = '#9400d3 #cc79a7 #882255 #332288 #56b4e9'
plot for [i=1:words(schemes)] 'dt_sweeps.dat' index (i-1) using 1:5 with linespoints pt 7 lc rgb word(colours, i) title word(schemes, i), a * (x / h0) with lines dt 2 lw 2 lc 'gray40' title 'order 1 (through implicit)', a * (x / h0)**2 with lines dt 3 lw 2 lc 'black' title 'order 2'
set ylabel 'max |G v| (velocity constraint)'
a = 5.910537e-07; h0 = 3.906250e-04
schemes = 'endpoint endpoint-o4 endpoint-o6 endpoint-o8 implicit'
colours = '#9400d3 #cc79a7 #882255 #332288 #56b4e9'
plot for [i=1:words(schemes)] 'dt_sweeps.dat' index (i-1) using 1:7 with linespoints pt 7 lc rgb word(colours, i) title word(schemes, i), a * (x / h0) with lines dt 2 lw 2 lc 'gray40' title 'order 1 (through endpoint)', a * (x / h0)**2 with lines dt 3 lw 2 lc 'black' title 'order 2'
unset multiplot
