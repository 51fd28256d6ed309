# btfx bench report: Rate against distortion: compression alone (the sweep's polygons, captured conditions, against the raw database's render)
# Run in this folder: gnuplot rate_distortion.gp
set terminal pngcairo size 960,640 enhanced font 'sans,11'
set output 'rate_distortion.png'
set title "Rate against distortion: compression alone (the sweep's polygons, captured conditions, against the raw database's render)"
set xlabel "stored bytes per polygon (all channels)"
set ylabel "PSNR against the raw database (dB)"
set grid
set key outside right top box
set logscale x
set offsets graph 0.02, graph 0.02, graph 0.05, graph 0.05
plot 'rate_distortion.dat' index 0 using 1:2 with linespoints title "svd", \
     'rate_distortion.dat' index 1 using 1:2 with linespoints title "tpe3", \
     'rate_distortion.dat' index 2 using 1:2 with linespoints title "tpe4", \
     'rate_distortion.dat' index 3 using 1:2 with linespoints title "tucker", \
     'rate_distortion.dat' index 4 using 1:2 with linespoints title "tpe3+lumchroma", \
     'rate_distortion.dat' index 5 using 1:2 with linespoints title "tpe3+refine", \
     'rate_distortion.dat' index 6 using 1:2 with linespoints title "tpe3+weighted", \
     'rate_distortion.dat' index 7 using 1:2 with linespoints title "tpe3+dcfactored", \
     'rate_distortion.dat' index 8 using 1:2 with linespoints title "tpe3+bits", \
     'rate_distortion.dat' index 9 using 1:2 with linespoints title "tpe3+compact", \
     'rate_distortion.dat' index 10 using 1:2 with linespoints title "tpe3+colour"
