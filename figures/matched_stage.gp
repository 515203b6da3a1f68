# Figs. 10 and 11 in reduced units, at the paper's transport stage: Phi_E against sigma
# at the Theta whose (Theta - Theta_c)/Theta_c is the paper's (2.6, 4.1, 5.9 with the model's
# Theta_c = 0.041; the matched_stage study), each normalised by its maximum beside Table 2's
# Eq. 27 shapes at the same stages; and Phi_E against (Theta - Theta_c)/Theta_c per sigma.
load "figures/common.gp"
if (!exists("thc")) thc = 0.041
name = "matched_stage"; load "figures/output.gp"
f = tables."/phie_vs_sigma.dat"
if (!file_ok(f)) { missing = f; load "figures/nodata.gp"; exit }
g = tables."/phie_vs_theta.dat"
n = blocks(f)
w = 1400; h = 620; load "figures/output.gp"
set multiplot layout 1,2 title sprintf("The paper's laws at its transport stage ({/Symbol Q}_c = %.3f)", thc)
set title "Fig. 10 in reduced units: {/Symbol F}_E / max_{/Symbol s} {/Symbol F}_E"
set xlabel "{/Symbol s}"; set ylabel "{/Symbol F}_E / max"; set yrange [0:1.3]; set key top right
emax(j) = block_max(f, j, 2)
shape(s, p, gm) = (s / (p * gm))**p * exp(p - s / gm)
# the paper's stages (Theta - Theta_c)/Theta_c for Table 2's rows 2-4
plot for [j=0:n-1] f index j u 1:($2 / emax(j)):($3 / emax(j)) w yerrorbars ls j+1 \
       t sprintf("ours, ({/Symbol Q} - {/Symbol Q}_c)/{/Symbol Q}_c = %.1f", (real(title_of(f, j)) - thc) / thc), \
     for [k=2:4] [0:4] '+' u 1:(shape($1, word(T2_P,k)+0, word(T2_G,k)+0)) w l ls 20 dt k \
       t sprintf("paper, Table 2 at %.1f", (word(PAPER_EXCESS,k) + 0) / 0.012)
set title "Fig. 11 in reduced units: {/Symbol F}_E against ({/Symbol Q} - {/Symbol Q}_c)/{/Symbol Q}_c"
set autoscale y; set logscale y; set xlabel "({/Symbol Q} - {/Symbol Q}_c) / {/Symbol Q}_c"
set ylabel "{/Symbol F}_E (W m^{-2})"; set key bottom right; set format y "10^{%L}"
keep = keep_blocks(g, "0.1 0.3 0.5 1 2")
plot for [j=1:words(keep)] g index (word(keep,j)+0) u ($1 / thc):($2 > 0 ? $2 : 1/0):3 w yerrorlines ls j \
       t "{/Symbol s} = ".title_of(g, word(keep,j)+0), \
     "+" u (0.049 / 0.012):(40) w p pt 3 ps 2.5 lc rgb "#777777" t "paper, Sect. 4.3: 40 W m^{-2} at {/Symbol s} 0.6"
unset multiplot
