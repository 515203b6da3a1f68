# The terminal and output file of a figure: set `name` (and optionally w, h in
# pixels) before loading. PNG by default; with -e "pdf=1" the same figure as
# PDF (pdfcairo), at the same proportions.
if (!exists("w")) w = 960
if (!exists("h")) h = 680
if (pdf) {
  set terminal pdfcairo size (w / 96.0), (h / 96.0) font "DejaVu Sans,9" enhanced
  set output out."/figures/".name.".pdf"
} else {
  set terminal pngcairo size w, h font "DejaVu Sans,12" enhanced
  set output out."/figures/".name.".png"
}
