# Figs. 10, 11, 14 and 15 in reduced units, at the paper's transport stage (the matched_stage
# study: the Theta whose (Theta - Theta_c)/Theta_c is the paper's 1.25, 2.6, 4.1 and 5.9, with
# this model's bedrock threshold as the threshold study measured it), each beside the paper's
# curves at the same stage: its Table 2 and Table 3 rows in order of stage.
load "figures/common.gp"
name = "matched_stage"; load "figures/output.gp"
f = tables."/phie_vs_sigma.dat"
if (!file_ok(f)) { missing = f; load "figures/nodata.gp"; exit }
g = tables."/phie_vs_theta.dat"; cf = tables."/cover_function.dat"; c33 = tables."/curves_eq33.dat"
# the threshold the study was fitted with (the last column of its MPM table)
if (!exists("thc")) { stats tables."/mpm.dat" u 5 nooutput; thc = STATS_min }
n = blocks(f)
stage(file, j) = (real(title_of(file, j)) - thc) / thc
stage_title(file, j) = sprintf("ours, stage %.2f ({/Symbol Q} = %s)", stage(file, j), title_of(file, j))
w = 1400; h = 1180; load "figures/output.gp"
set multiplot layout 2,2 title sprintf("The paper's laws at its transport stage, ({/Symbol Q} - {/Symbol Q}_c)/{/Symbol Q}_c, with {/Symbol Q}_c = %.4f (the paper's 0.012)", thc)

set title "Fig. 10 in reduced units: {/Symbol F}_E / max_{/Symbol s} {/Symbol F}_E"
set xlabel "{/Symbol s}"; set ylabel "{/Symbol F}_E / max"; set yrange [0:1.3]; set key top right
emax(j) = block_max(f, j, 2)
shape(s, p, gm) = (s / (p * gm))**p * exp(p - s / gm)
plot for [j=0:n-1] f index j u 1:($2 / emax(j)):($3 / emax(j)) w yerrorbars ls j+1 t stage_title(f, j), \
     for [k=1:4] [0:4] '+' u 1:(shape($1, word(T2_P,k)+0, word(T2_G,k)+0)) w l ls 20 dt k+1 \
       t sprintf("paper, Table 2 at stage %.2f", (word(PAPER_EXCESS,k) + 0) / 0.012)

set title "Fig. 11 in reduced units: {/Symbol F}_E against ({/Symbol Q} - {/Symbol Q}_c)/{/Symbol Q}_c"
set autoscale y; set logscale y; set xlabel "({/Symbol Q} - {/Symbol Q}_c) / {/Symbol Q}_c"
set ylabel "{/Symbol F}_E (W m^{-2})"; set key bottom right; set format y "10^{%L}"
keep = keep_blocks(g, "0.1 0.3 0.5 1 2")
plot for [j=1:words(keep)] g index (word(keep,j)+0) u ($1 / thc):($2 > 0 ? $2 : 1/0):3 w yerrorlines ls j \
       t "{/Symbol s} = ".title_of(g, word(keep,j)+0), \
     "+" u (0.049 / 0.012):(40) w p pt 3 ps 2.5 lc rgb "#777777" t "paper, Sect. 4.3: 40 W m^{-2} at {/Symbol s} 0.6"

set title "Fig. 14 at the matched stage: F against {/Symbol s}, ours (points, Eq. 32)\nwith the linear (Eq. 2, dashed) and exponential (Eq. 3, dotted) models on our Q_s"
unset logscale y; set format y "%g"; set yrange [0:1.5]; set xlabel "{/Symbol s}"; set ylabel "F"
set key top right
m = blocks(cf); cm = tables."/fig14_cover_models.dat"
plot for [j=0:m-1] cf index j u 1:2:3 w yerrorbars ls j+1 t stage_title(cf, j), \
     for [j=0:m-1] cm index j u 1:2 w l ls j+1 dt 2 notitle, \
     for [j=0:m-1] cm index j u 1:3 w l ls j+1 dt 3 notitle, \
     1 w l ls 20 t "paper: F = 1 as {/Symbol s} {/Symbol \256} 0 (K = 1)"

set title "Fig. 15 at the matched stage: F with Table 3's tails (Eq. 33) at the same stage,\nfrom our F at {/Symbol s} = 1 ({/Symbol s}_0 = 20 ({/Symbol Q} - {/Symbol Q}_c), the paper's)"
set logscale y; set autoscale y; set format y "10^{%L}"; set ylabel "F"
f1(j) = block_at(cf, j, 1.0, 2)
plot for [j=0:m-1] cf index j u 1:2:3 w yerrorbars ls j+1 t stage_title(cf, j), \
     for [j=0:(m < 4 ? m : 4)-1] [1:4] '+' u 1:(f1(j) * exp(-(word(T3_PHI,j+1)+0) * ($1 - 1) / (3 * 20 * (word(PAPER_EXCESS,j+1)+0)))) \
       w l ls j+1 dt 2 t sprintf("paper, Table 3 at stage %.2f", (word(PAPER_EXCESS,j+1)+0) / 0.012)
unset multiplot
