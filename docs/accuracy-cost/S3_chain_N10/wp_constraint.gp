# Work-precision: error against the stepping wall time (median of the repeats).
set terminal pngcairo size 1400,640 noenhanced
set logscale xy
set format y '%.0e'
set format x '%.0e'
set grid
set key below horizontal
set output 'wp_constraint.png'
set multiplot layout 1,2 title 'S3_N10: constraint error vs cost (lower left is better; exact zeros drawn at 1e-17)'
set xlabel 'wall time of the stepping (s)'
set ylabel 'max |g| (position constraint)'
schemes = 'endpoint endpoint-o4 endpoint-o6 endpoint-o8 endpoint-adaptive endpoint-reduced endpoint-o4-reduced endpoint-o6-reduced endpoint-o8-reduced endpoint-adaptive-reduced cvode cvode-bdf ida'
colours = '#9400d3 #cc79a7 #882255 #332288 #117733 #c77dff #f4a6cf #c06080 #7f73c9 #66c2a5 #e69f00 #0072b2 #d55e00'
plot for [i=1:words(schemes)] 'wp.dat' index (i-1) using 2:6 with linespoints pt 7 lc rgb word(colours, i) title word(schemes, i)
set ylabel 'max |G v| (velocity constraint)'
schemes = 'endpoint endpoint-o4 endpoint-o6 endpoint-o8 endpoint-adaptive endpoint-reduced endpoint-o4-reduced endpoint-o6-reduced endpoint-o8-reduced endpoint-adaptive-reduced cvode cvode-bdf ida'
colours = '#9400d3 #cc79a7 #882255 #332288 #117733 #c77dff #f4a6cf #c06080 #7f73c9 #66c2a5 #e69f00 #0072b2 #d55e00'
plot for [i=1:words(schemes)] 'wp.dat' index (i-1) using 2:7 with linespoints pt 7 lc rgb word(colours, i) title word(schemes, i)
unset multiplot
