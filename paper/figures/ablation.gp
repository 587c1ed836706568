# Distance-constraint ablation: nearest-neighbour spacing of the chosen views and coverage proxies,
# beta from the search versus beta = 0.  gnuplot -e "out='paper/out'" ablation.gp
data = out.'/data/alpha.dat'
do for [t in "pngcairo pdfcairo"] {
  set terminal @t size 9in,3.6in font "Sans,11" enhanced
  set output out.'/figures/ablation.'.(t eq "pngcairo" ? "png" : "pdf")
  set multiplot layout 1,2
  set grid; set key bottom right; set xlabel "alpha"; set xrange [0.5:7.5]
  set ylabel "min nearest-neighbour distance of chosen views (m)"
  plot data u 1:19 w linespoints lw 2 pt 7 t "beta from the search", data u 1:20 w linespoints lw 2 pt 5 dt 2 t "beta = 0"
  set ylabel "mean widest baseline per voxel (deg, proxy)"
  plot data u 1:21 w linespoints lw 2 pt 7 t "beta from the search", data u 1:22 w linespoints lw 2 pt 5 dt 2 t "beta = 0"
  unset multiplot
}
