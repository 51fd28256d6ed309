# btfx bench report: Compression time against error
# Run in this folder: gnuplot compress_time.gp
set terminal pngcairo size 960,640 enhanced font 'sans,11'
set output 'compress_time.png'
set title "Compression time against error"
set xlabel "PSNR against the raw database, captured conditions (dB)"
set ylabel "CPU ms per polygon (one core)"
set grid
set key outside right top box
set logscale y
set offsets graph 0.02, graph 0.02, graph 0.05, graph 0.05
plot 'compress_time.dat' index 0 using 1:2 with linespoints title "svd", \
     'compress_time.dat' index 1 using 1:2 with linespoints title "tpe3", \
     'compress_time.dat' index 2 using 1:2 with linespoints title "tpe4", \
     'compress_time.dat' index 3 using 1:2 with linespoints title "tucker", \
     'compress_time.dat' index 4 using 1:2 with linespoints title "tpe3+lumchroma", \
     'compress_time.dat' index 5 using 1:2 with linespoints title "tpe3+refine", \
     'compress_time.dat' index 6 using 1:2 with linespoints title "tpe3+weighted", \
     'compress_time.dat' index 7 using 1:2 with linespoints title "tpe3+dcfactored", \
     'compress_time.dat' index 8 using 1:2 with linespoints title "tpe3+bits", \
     'compress_time.dat' index 9 using 1:2 with linespoints title "tpe3+compact", \
     'compress_time.dat' index 10 using 1:2 with linespoints title "tpe3+colour"
