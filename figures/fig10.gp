# Fig. 10: the energy flux to the bedrock Phi_E against sigma with the Eq. 27 fits
# (dashed: p = 1), ours beside the paper's, one curve per Theta (bedload-fit tables).
load "figures/common.gp"
name = "fig10"; load "figures/output.gp"
f = tables."/phie_vs_sigma.dat"
if (!file_ok(f)) { missing = f; load "figures/nodata.gp"; exit }
c = tables."/curves_eq27.dat"; n = blocks(f)
set title "Fig. 10: energy flux to the bedrock against {/Symbol s} with Eq. 27 (dashed: p = 1)"
set xlabel "{/Symbol s}"; set ylabel "{/Symbol F}_E (W m^{-2})"; set key top right
idx = keep_blocks(f, PAPER_THETAS)
# a study without the paper's Theta (the quick study) draws every Theta it has
if (words(idx) == 0) { idx = ""; do for [i=0:n-1] { idx = idx.sprintf("%d ", i) } }
w = 1400; h = 620; load "figures/output.gp"
set multiplot layout 1,2 title "Fig. 10: energy flux to the bedrock against {/Symbol s} with Eq. 27"
set title "ours, with our Eq. 27 fits (dashed: p = 1)"
plot for [j=1:words(idx)] f index (word(idx,j)+0) u 1:2:3 w yerrorbars ls j t "{/Symbol Q} = ".title_of(f, word(idx,j)+0), \
     for [j=1:words(idx)] c index (word(idx,j)+0) u 1:2 w l ls j notitle, \
     for [j=1:words(idx)] c index (word(idx,j)+0) u 1:3 w l ls j dt 2 notitle, \
     "+" u (0.6):(40) w p pt 3 ps 2.5 lc rgb "#777777" t "paper, Sect. 4.3: 40 W m^{-2} ({/Symbol Q} 0.061, {/Symbol s} 0.6)"
# Table 2 gives p and gamma but not Psi: compare the shapes, each normalised by its maximum
set title "normalised by the maximum: ours (points) and Table 2's Eq. 27 (grey)"
set ylabel "{/Symbol F}_E / max_{/Symbol s} {/Symbol F}_E"; set yrange [0:1.3]; set key right center
emax(j) = block_max(f, word(idx,j)+0, 2)
shape(s, p, g) = (s / (p * g))**p * exp(p - s / g)
plot for [j=1:words(idx)] f index (word(idx,j)+0) u 1:($2 / emax(j)):($3 / emax(j)) w yerrorbars ls j t "{/Symbol Q} = ".title_of(f, word(idx,j)+0), \
     for [k=1:4] [0:4] '+' u 1:(shape($1, word(T2_P,k)+0, word(T2_G,k)+0)) w l ls 20 dt k+1 \
         t "paper, {/Symbol Q} - {/Symbol Q}_c = ".word(PAPER_EXCESS,k)." (p ".word(T2_P,k).", {/Symbol g} ".word(T2_G,k).")"
unset multiplot
