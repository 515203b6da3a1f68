# Fig. 7: Q_s against sigma with the Eq. 23 saturation curves Q_t (1 - e^(-sigma/sigma_0)),
# one curve per Theta (bedload-fit tables).
load "figures/common.gp"
name = "fig07"; load "figures/output.gp"
f = tables."/qs_vs_sigma.dat"
if (!file_ok(f)) { missing = f; load "figures/nodata.gp"; exit }
c = tables."/curves_eq23.dat"; n = blocks(f)
set title "Fig. 7: Q_s against {/Symbol s} with Eq. 23, Q_t (1 - e^{-{/Symbol s}/{/Symbol s}_0})"
set xlabel "{/Symbol s}"; set ylabel "Q_s (kg m^{-1} s^{-1})"
idx = keep_blocks(f, PAPER_THETAS)
# the paper's Eq. 23 has sigma_0 = 20 (Theta - Theta_c) (Eq. 24, Theta_c = 0.012); its Q_t is
# not printed, so the grey curves carry our largest flux at each Theta: compare the shapes
qmax(j) = block_max(f, word(idx,j)+0, 2)
s0(j) = 20 * (title_of(f, word(idx,j)+0) - 0.012)
set key top left
plot for [j=1:words(idx)] f index (word(idx,j)+0) u 1:2:3 w yerrorbars ls j t "{/Symbol Q} = ".title_of(f, word(idx,j)+0), \
     for [j=1:words(idx)] c index (word(idx,j)+0) u 1:2 w l ls j notitle, \
     for [j=1:words(idx)] [0:4] '+' u 1:(qmax(j) * (1 - exp(-$1 / s0(j))) / (1 - exp(-4 / s0(j)))) w l ls 20 \
         t (j == 1 ? "paper: Eq. 23 with {/Symbol s}_0 = 20({/Symbol Q} - 0.012), scaled to our flux at {/Symbol s} = 4" : "")
