# Coverage proxies of ours, random and pattern at matched view counts.  gnuplot -e "out='paper/out'" baselines.gp
data = out.'/data/alpha.dat'
do for [t in "pngcairo pdfcairo"] {
  set terminal @t size 9in,3.6in font "Sans,11" enhanced
  set output out.'/figures/baselines.'.(t eq "pngcairo" ? "png" : "pdf")
  set multiplot layout 1,2
  set grid; set key bottom right; set xlabel "alpha (ours); baselines use the same view count"; set xrange [0.5:7.5]
  set ylabel "share of true surface seen by >= 2 views (proxy)"
  plot data u 1:11 w linespoints lw 2 pt 7 t "osvp", data u 1:13 w linespoints lw 1.5 pt 9 t "random", data u 1:14 w linespoints lw 1.5 pt 11 t "pattern"
  set ylabel "share seen by >= alpha views (proxy)"
  plot data u 1:15 w linespoints lw 2 pt 7 t "osvp", data u 1:17 w linespoints lw 1.5 pt 9 t "random", data u 1:18 w linespoints lw 1.5 pt 11 t "pattern"
  unset multiplot
}
