# Prior quality: plans from the true mesh and from degraded priors, evaluated on the truth.
data = out.'/data/prior.dat'
do for [t in "pngcairo pdfcairo"] {
  set terminal @t size 7in,3.8in font "Sans,11" enhanced
  set output out.'/figures/prior_quality.'.(t eq "pngcairo" ? "png" : "pdf")
  set style data histograms; set style histogram clustered gap 1; set style fill solid 0.8 border -1
  set grid y; set yrange [0:1.05]; set key outside right
  set ylabel "share of the true surface (proxy)"
  set title "plans at alpha 6 from the prior, evaluated on the true mesh"
  plot data u 2:xtic(1) t "seen by >= 1", '' u 3 t "seen by >= 2", '' u 4 t "seen by >= alpha"
}
