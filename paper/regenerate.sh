#!/usr/bin/env bash
# Regenerates paper/out/ (tables as Markdown and LaTeX, figures as PNG and PDF) from nothing but
# the public meshes: set-up, build, fetch the meshes, run the experiments, draw the figures.
#   paper/regenerate.sh [--only REGEX] [--alphas LO-HI] [--views authors|N]
# The default --views authors reads the paper authors' view patterns from the data root
# ($OSVP_DATA, else ../shared beside the repository; see analysis/environment/data_root.hpp); --views 144 uses
# osvp's own Tammes set and needs no data.
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
scripts/setup-debian.sh
cmake --workflow --preset build
cache=$(scripts/fetch-meshes.sh | tail -n 1)
out=paper/out
# Only folders this script made are removed: they hold its marker file.
marker=.osvp-paper-output
for dir in "$out" "$out.new"; do
  if [ -e "$dir" ] && [ ! -e "$dir/$marker" ]; then
    echo "paper: $dir exists and was not written by paper/regenerate.sh (no $marker): move it away" >&2
    exit 1
  fi
done
rm -rf "$out.new"
mkdir -p "$out.new/figures"
touch "$out.new/$marker"
build/release/paper/osvp_paper --meshes "$cache" --out "$out.new" "$@"
for gp in views_movement ablation baselines prior_quality; do
  gnuplot -e "out='$out.new'" "paper/figures/$gp.gp"
done
for views in "$out.new"/data/views_*.dat; do
  object=$(basename "$views" .dat); object=${object#views_}
  gnuplot -e "out='$out.new'; object='$object'" paper/figures/view_configuration.gp
done
rm -rf "$out" && mv "$out.new" "$out"
echo "paper: regenerated $out in $(( $(date +%s) - start )) s"
