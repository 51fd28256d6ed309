# btfx bench report: Tensor error against size per channel (the paper's Table 2 points marked)
# Run in this folder: gnuplot rate_tensor.gp
set terminal pngcairo size 960,640 enhanced font 'sans,11'
set output 'rate_tensor.png'
set title "Tensor error against size per channel (the paper's Table 2 points marked)"
set xlabel "stored bytes per polygon and colour channel"
set ylabel "|R| / |A|"
set grid
set key outside right top box
set logscale x
set logscale y
set offsets graph 0.02, graph 0.02, graph 0.05, graph 0.05
set label 'paper SVD' at 46703,0.01 offset 1,-1.2 left font ',9'
set label 'paper 3D TPE' at 19107,0.01 offset -1,-1.2 right font ',9'
set label 'paper 4D TPE' at 21072,0.01 offset 0,1.2 center font ',9'
plot 'rate_tensor.dat' index 0 using 1:2 with linespoints title "svd", \
     'rate_tensor.dat' index 1 using 1:2 with linespoints title "tpe3", \
     'rate_tensor.dat' index 2 using 1:2 with linespoints title "tpe4", \
     'rate_tensor.dat' index 3 using 1:2 with linespoints title "tucker", \
     'rate_tensor.dat' index 4 using 1:2 with linespoints title "tpe3+lumchroma", \
     'rate_tensor.dat' index 5 using 1:2 with linespoints title "tpe3+refine", \
     'rate_tensor.dat' index 6 using 1:2 with linespoints title "tpe3+weighted", \
     'rate_tensor.dat' index 7 using 1:2 with linespoints title "tpe3+dcfactored", \
     'rate_tensor.dat' index 8 using 1:2 with linespoints title "tpe3+bits", \
     'rate_tensor.dat' index 9 using 1:2 with linespoints title "tpe3+compact", \
     'rate_tensor.dat' index 10 using 1:2 with linespoints title "tpe3+colour", \
     'rate_tensor-marks.dat' using 1:2 with points pt 7 ps 2 lc rgb 'black' title "paper Table 2 (|R|/|A| about 0.01)"
