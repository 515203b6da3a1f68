# Fig. 8: the transport capacity Q_t and the saturation supply sigma_0 of the Eq. 23
# fits against Theta - Theta_c, with the paper's sigma_0 = 20 (Theta - Theta_c) (Eq. 24).
load "figures/common.gp"
name = "fig08"; load "figures/output.gp"
f = tables."/eq24_sigma0.dat"
if (!file_ok(f)) { missing = f; load "figures/nodata.gp"; exit }
set multiplot layout 1,2 title "Fig. 8: transport capacity Q_t and {/Symbol s}_0 (Eqs. 23-24)"
set logscale xy; set xlabel "{/Symbol Q} - {/Symbol Q}_c"; set ylabel "Q_t (kg m^{-1} s^{-1})"
# the paper's beta = 1.5 (Fig. 8) as a slope, through our point at the largest excess
x_last = system("awk '!/^#/ && NF >= 4 && $1 > m {m = $1; q = $4} END {print m+0}' ".f) + 0
q_last = system("awk '!/^#/ && NF >= 4 && $1 > m {m = $1; q = $4} END {print q+0}' ".f) + 0
plot f u 1:4:5 w yerrorbars ls 1 t "Q_t (Eq. 23 fits)", \
     f u 1:(column(4)) smooth unique w l ls 1 dt 3 notitle, \
     (x_last > 0 ? q_last * (x / x_last)**1.5 : 1/0) w l ls 20 t "paper: Q_t {/Symbol \265} ({/Symbol Q} - {/Symbol Q}_c)^{1.5}, through our last point"
unset logscale; set ylabel "{/Symbol s}_0"
plot f u 1:2:3 w yerrorbars ls 2 t "{/Symbol s}_0 (Eq. 23 fits)", 20*x w l ls 20 t "paper: {/Symbol s}_0 = 20 ({/Symbol Q} - {/Symbol Q}_c)"
unset multiplot
