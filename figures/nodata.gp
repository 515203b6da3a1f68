# Draws a figure that says its data did not come out (set `missing` to the
# file that is missing, and `name` as for output.gp), instead of failing.
unset key; unset tics; unset border; unset title
set xrange [0:1]; set yrange [0:1]
set label 99 "Fig. ".substr(name, 4, 5).": NO DATA" at 0.5, 0.6 center font ",22" tc rgb "#b00000"
set label 98 missing." did not come out" at 0.5, 0.45 center tc rgb "#b00000" noenhanced
plot 2 notitle
