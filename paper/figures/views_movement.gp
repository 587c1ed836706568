# Planned views and movement cost over alpha: ours (mean +- sd over objects), the paper's Table I,
# and the random / pattern baselines at the same view counts.  gnuplot -e "out='paper/out'" views_movement.gp
data = out.'/data/alpha.dat'
do for [t in "pngcairo pdfcairo"] {
  set terminal @t size 9in,3.6in font "Sans,11" enhanced
  set output out.'/figures/views_movement.'.(t eq "pngcairo" ? "png" : "pdf")
  set multiplot layout 1,2
  set grid; set key top left; set xlabel "alpha (views required per voxel)"; set xrange [0.5:7.5]
  set ylabel "planned views"
  plot data u 1:2:3 w yerrorlines lw 2 pt 7 t "osvp (public meshes)", data u 1:4 w linespoints lw 2 pt 5 dt 2 t "paper, Table I"
  set ylabel "movement cost (m)"
  plot data u 1:5:6 w yerrorlines lw 2 pt 7 t "osvp", data u 1:7 w linespoints lw 2 pt 5 dt 2 t "paper, Table I", \
       data u 1:8 w linespoints lw 1.5 pt 9 t "random (matched views)", data u 1:9 w linespoints lw 1.5 pt 11 t "pattern (matched views)"
  unset multiplot
}
