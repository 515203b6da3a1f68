# A synthetic year of flows and supplies (reference_data/hydrograph_example.csv):
# the incision rate by route (Eq. 25 law, interpolated runs) and cover model, and the
# Theta and sigma driving it (bedload-fit longterm, beyond the paper).
load "figures/common.gp"
w = 1200; h = 640; name = "longterm"; load "figures/output.gp"
# beyond the paper (its Sect. 4.4 proposal): a year of floods, day by day
f = out."/longterm/example.dat"
if (!file_ok(f)) { missing = f; load "figures/nodata.gp"; exit }
j = out."/longterm/example.json"
mean_of(route) = system(sprintf("awk '/\"%s\": *\\{/{s=1} s && /\"mean_mm_per_yr\"/{gsub(/[^0-9.eE+-]/,\"\",$2); print $2; exit}' %s", route, j)) + 0
set multiplot layout 2,1 title "A synthetic year (reference\\_data/hydrograph\\_example.csv): incision rate by route and cover model"
set lmargin 12; set rmargin 12
set xrange [0:365]; set xtics 30
set ylabel "I (m yr^{-1})"; set key top left
set format x ""
set title sprintf("means over the year: law %.2g, run grid %.2g, linear cover %.2g, exponential cover %.2g mm/yr", \
                  mean_of("law"), mean_of("grid"), mean_of("linear"), mean_of("exponential"))
plot f u 0:4 w l ls 1 t "Eq. 25 law route (the paper's cover function)", f u 0:5 w l ls 2 dt 2 t "interpolated runs", \
     f u 0:6 w l ls 3 t "linear cover (Sklar and Dietrich 2004)", f u 0:7 w l ls 4 t "exponential cover (Turowski et al. 2007)"
set format x "%g"; unset title
set xlabel "day"; set ylabel "{/Symbol Q}"; set y2label "{/Symbol s}"; set y2tics; set ytics nomirror
plot f u 0:2 w l ls 5 t "Shields number {/Symbol Q}", f u 0:3 axes x1y2 w l ls 6 t "supply {/Symbol s}"
unset multiplot
