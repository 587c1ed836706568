# One object's plan at alpha 6 in 3-D: prior voxels, planned views numbered in visiting order, path.
#   gnuplot -e "out='paper/out'; object='elephant'" view_configuration.gp
do for [t in "pngcairo pdfcairo"] {
  set terminal @t size 6in,5in font "Sans,10" enhanced
  set output out.'/figures/views_'.object.'.'.(t eq "pngcairo" ? "png" : "pdf")
  set view 62, 35; set view equal xyz; set xyplane at 0
  set xrange [-3.2:3.2]; set yrange [-3.2:3.2]; set zrange [0:3.2]
  unset key; set border 0; unset xtics; unset ytics; unset ztics
  set title object.": planned views (red = start) and path"
  plot_voxels = out.'/data/voxels_'.object.'.dat'
  splot plot_voxels u 1:2:3 w p pt 7 ps 0.25 lc rgb "#9a9a9a", \
        out.'/data/path_'.object.'.dat' u 1:2:3 w l lw 1.5 lc rgb "#e08a00", \
        out.'/data/views_'.object.'.dat' u 1:2:3:($4 == 1 ? 0xd62828 : 0x1f5fbf) w p pt 7 ps 1.2 lc rgb variable, \
        out.'/data/views_'.object.'.dat' u 1:2:3:(sprintf("%d", $4)) w labels offset 0,0.8 font ",7"
}
