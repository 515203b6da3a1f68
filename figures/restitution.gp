# The restitution study (beyond the paper): (a) Phi_E against sigma, one curve per
# coefficient of restitution e with its Eq. 27 fit, (b) Eq. 27's p and sigma_m against e.
load "figures/common.gp"
w = 1400; h = 620; name = "restitution"; load "figures/output.gp"
# beyond the paper: Phi_E(sigma) for each coefficient of restitution, and Eq. 27's p, sigma_m against e
if (!exists("tables")) tables = out."/restitution/tables"
f = tables."/phie_vs_sigma.dat"; g = tables."/eq27_by_family.dat"; c = tables."/curves_eq27.dat"
if (!file_ok(f)) { missing = f; load "figures/nodata.gp"; exit }
set multiplot layout 1,2 title "Restitution study (beyond the paper, Sect. 4.2): {/Symbol Q} = 0.083"
set title "(a) {/Symbol F}_E against {/Symbol s}, one curve per e (lines: Eq. 27 fits)"
set xlabel "{/Symbol s}"; set ylabel "{/Symbol F}_E (W m^{-2})"; set key top right
n = blocks(f)
# block i's coefficient of restitution, from its family label (contact.restitution=E)
e_of(f, i) = system(sprintf("awk '/^# .*(sigma|theta) = /{if (n++ == %d) {match($0, /restitution=[0-9.]+/); print substr($0, RSTART + 12, RLENGTH - 12)}}' %s", i, f))
plot for [i=0:n-1] f index i u 1:2:3 w yerrorbars ls (i % 6) + 1 t "e = ".e_of(f, i), \
     for [i=0:n-1] c index i u 1:2 w l ls (i % 6) + 1 notitle
set title "(b) Eq. 27 against e"
set xlabel "coefficient of restitution e"; set ylabel "p"; set y2label "{/Symbol s}_m = p {/Symbol g}"
set y2tics; set ytics nomirror; set xrange [0:1]; set yrange [-2:5]; set key top left Left reverse
if (file_ok(g)) {
  plot g u 1:3:4 w yerrorlines ls 1 t "p", g u 1:7:8 axes x1y2 w yerrorlines ls 2 t "{/Symbol s}_m", \
       2.70 w l ls 20 t "paper at Θ − Θc = 0.049 (e = 0.3 in its text): p = 2.70"
} else {
  set label 1 "no Eq. 27 fit converged" at graph 0.5, graph 0.5 center; plot 1/0 notitle
}
unset multiplot
