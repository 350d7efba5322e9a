# Errors against the step size (SUNDIALS: output interval), with order lines.
set terminal pngcairo size 1400,640 noenhanced
set logscale xy
set format y '%.0e'
set format x '%.0e'
set grid
set key below horizontal
set output 'error_vs_dt.png'
set multiplot layout 1,3 title 'S3_N10: errors vs dt'
set xlabel 'time step dt (s)'
set ylabel 'max trajectory error over the run (relative)'
a = 6.709131e-05; h0 = 6.250000e-04
schemes = 'endpoint endpoint-o4 endpoint-o6 endpoint-o8 endpoint-reduced endpoint-o4-reduced endpoint-o6-reduced endpoint-o8-reduced'
colours = '#9400d3 #cc79a7 #882255 #332288 #c77dff #f4a6cf #c06080 #7f73c9'
plot for [i=1:words(schemes)] 'dt_sweeps.dat' index (i-1) using 1:4 with linespoints pt 7 lc rgb word(colours, i) title word(schemes, i), a * (x / h0) with lines dt 2 lw 2 lc 'gray40' title 'order 1 (through endpoint)', a * (x / h0)**2 with lines dt 3 lw 2 lc 'black' title 'order 2'
set ylabel 'max |dE| (relative energy change)'
a = 1.664769e-13; h0 = 6.250000e-04
schemes = 'endpoint endpoint-o4 endpoint-o6 endpoint-o8 endpoint-reduced endpoint-o4-reduced endpoint-o6-reduced endpoint-o8-reduced'
colours = '#9400d3 #cc79a7 #882255 #332288 #c77dff #f4a6cf #c06080 #7f73c9'
plot for [i=1:words(schemes)] 'dt_sweeps.dat' index (i-1) using 1:5 with linespoints pt 7 lc rgb word(colours, i) title word(schemes, i), a * (x / h0) with lines dt 2 lw 2 lc 'gray40' title 'order 1 (through endpoint-o6)', a * (x / h0)**2 with lines dt 3 lw 2 lc 'black' title 'order 2'
set ylabel 'max |G v| (velocity constraint)'
a = 2.913513e-02; h0 = 6.250000e-04
schemes = 'endpoint endpoint-o4 endpoint-o6 endpoint-o8 endpoint-reduced endpoint-o4-reduced endpoint-o6-reduced endpoint-o8-reduced'
colours = '#9400d3 #cc79a7 #882255 #332288 #c77dff #f4a6cf #c06080 #7f73c9'
plot for [i=1:words(schemes)] 'dt_sweeps.dat' index (i-1) using 1:7 with linespoints pt 7 lc rgb word(colours, i) title word(schemes, i), a * (x / h0) with lines dt 2 lw 2 lc 'gray40' title 'order 1 (through endpoint)', a * (x / h0)**2 with lines dt 3 lw 2 lc 'black' title 'order 2'
unset multiplot
