# Fig. 15: the cover function F (Eq. 32) with the exponential tails of Eq. 33 for
# sigma > 1 and the static cover C (open symbols), on a log axis, one colour per Theta.
load "figures/common.gp"
name = "fig15"; load "figures/output.gp"
f = tables."/cover_function.dat"
if (!file_ok(f)) { missing = f; load "figures/nodata.gp"; exit }
c = tables."/curves_eq33.dat"; n = blocks(f)
set title "Fig. 15: cover function F (Eq. 32, points) with the exponential tails of Eq. 33 ({/Symbol s} > 1)\nand the static cover C (open symbols)"
set logscale y; set xlabel "{/Symbol s}"; set ylabel "F, C"; set key top right
idx = keep_blocks(f, PAPER_THETAS)
kk(j) = paper_k(title_of(f, word(idx,j)+0) + 0)
# our F at sigma = 1 in block j (where Table 3's tail is anchored to compare slopes)
f1(j) = block_at(f, word(idx,j)+0, 1.0, 2)
plot for [j=1:words(idx)] f index (word(idx,j)+0) u 1:2:3 w yerrorbars ls j t "{/Symbol Q} = ".title_of(f, word(idx,j)+0), \
     for [j=1:words(idx)] c index (word(idx,j)+0) u 1:2 w l ls j notitle, \
     for [j=1:words(idx)] f index (word(idx,j)+0) u 1:($4 > 0 ? $4 : 1/0) w p ls j pt 6 notitle, \
     for [j=1:words(idx)] [1:4] '+' u 1:(f1(j) * exp(-(word(T3_PHI,kk(j))+0) * ($1 - 1) / (3 * 20 * (word(PAPER_EXCESS,kk(j))+0)))) w l ls 20 \
         t (j == 1 ? "paper: Table 3 slopes {/Symbol f}' (Eq. 33, {/Symbol s}_0 = 20({/Symbol Q} - {/Symbol Q}_c)), from our F({/Symbol s} = 1)" : ""), \
     1 w l ls 20 dt 3 t "paper: F = 1 (K = 1)"
