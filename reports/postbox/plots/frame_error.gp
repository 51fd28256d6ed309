# btfx bench report: Frame time against error (tpe3 cut to K terms per tensor, 1280x720, still camera)
# Run in this folder: gnuplot frame_error.gp
set terminal pngcairo size 960,640 enhanced font 'sans,11'
set output 'frame_error.png'
set title "Frame time against error (tpe3 cut to K terms per tensor, 1280x720, still camera)"
set xlabel "ms per frame (median)"
set ylabel "PSNR against the truth, lattice views (dB)"
set grid
set key outside right top box
set logscale x
set offsets graph 0.02, graph 0.02, graph 0.05, graph 0.05
plot 'frame_error.dat' index 0 using 1:2 with linespoints title "decode path", \
     'frame_error.dat' index 0 using 1:2:3 with labels offset 0.8,0.6 font ',8' notitle, \
     'frame_error.dat' index 1 using 1:2 with linespoints title "factored path", \
     'frame_error.dat' index 1 using 1:2:3 with labels offset 0.8,0.6 font ',8' notitle
