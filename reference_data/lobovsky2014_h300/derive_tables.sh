#!/usr/bin/env bash
# derive_tables.sh -- regenerate the project's Lobovsky et al. (2014) H = 300 mm
# reference tables from the raw redistributed figure data.
#
# Usage: derive_tables.sh RAW_DIR [OUT_DIR]
#   RAW_DIR  folder holding water_level/, surge_front/ and pressure/ (the
#            lobovsky2014_h300 folder of the raw collection; its parent is
#            accepted too)
#   OUT_DIR  where the CSV tables are written (default: this script's folder)
#
# The committed CSV files are exactly this script's output. The summary
# statistics quoted in ../README.md are printed on stdout.
# Only POSIX sh and POSIX awk features are used (tested with bash and dash,
# mawk; mktemp -d is the one non-POSIX utility). All numbers are printed with
# a fixed format: T* with %.7g, every other value with %.6g.

# Word splitting of "set -- $(...)" and the eval-assigned per-gauge variables are intended:
# shellcheck disable=SC2046,SC2154
set -eu
LC_ALL=C
export LC_ALL

if [ $# -lt 1 ] || [ $# -gt 2 ]; then
    echo "usage: $0 RAW_DIR [OUT_DIR]" >&2
    exit 2
fi
RAW=$1
if [ -d "$RAW/lobovsky2014_h300" ]; then RAW=$RAW/lobovsky2014_h300; fi
OUT=${2:-$(cd "$(dirname "$0")" && pwd)}
for d in water_level surge_front pressure; do
    [ -d "$RAW/$d" ] || { echo "error: $RAW/$d not found" >&2; exit 1; }
done
[ -d "$OUT" ] || { echo "error: output folder $OUT not found" >&2; exit 1; }

TFMT='%.7g'   # T*
VFMT='%.6g'   # H*, L*, P*

die() { echo "error: $*" >&2; exit 1; }

# --- common header text ------------------------------------------------------
citation() {
    cat <<'EOF'
# Source: L. Lobovský, E. Botia-Vera, F. Castellana, J. Mas-Soler, A. Souto-Iglesias,
#   "Experimental investigation of dynamic pressure loads during dam break",
#   J. Fluids Struct. 48 (2014) 407–434, doi:10.1016/j.jfluidstructs.2014.03.009
#   (preprint arXiv:1308.0115). Experiment: tank 1.610 x 0.600 x 0.150 m, water
#   column 0.600 m long x 0.300 m high (H = 0.3 m) against the left wall, dry bed,
#   gate at x = 0.600 m lifted upward.
EOF
}

# --- checked reading of a whitespace-separated two-column raw file -----------
# Prints "T* value" lines; fails on anything that is not two numbers or on a
# non-increasing T*.
read_two_columns() {
    awk -v f="$1" '
        function isnum(s) { return s ~ /^[-+]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$/ }
        /^#/ { next }
        /^[ \t\r]*$/ { next }
        {
            sub(/\r$/, "")
            if (NF != 2 || !isnum($1) || !isnum($2)) { printf "error: %s line %d: not two numbers\n", f, NR > "/dev/stderr"; bad = 1; exit 1 }
            if (n > 0 && $1 + 0 <= prev) { printf "error: %s line %d: T* not increasing\n", f, NR > "/dev/stderr"; bad = 1; exit 1 }
            prev = $1 + 0; n++
            print $1, $2
        }
        END { if (!bad && n == 0) { printf "error: %s: no data\n", f > "/dev/stderr"; exit 1 } }
    ' "$1"
}

# --- water levels (Fig. 16) ----------------------------------------------------
WL=$RAW/water_level
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT INT TERM
# Tables are assembled in $TMP/out and moved into place only when all succeeded.
DEST=$OUT
OUT=$TMP/out
mkdir "$OUT"

# Identify every raw file's series from its own '# ETSIN 0x' header line.
: > "$TMP/map"
for f in "$WL"/Fig16_WaterLevels_H*_*.dat; do
    [ -f "$f" ] || die "no Fig16_WaterLevels_H*_*.dat files in $WL"
    b=$(basename "$f")
    g=$(echo "$b" | sed -n 's/^Fig16_WaterLevels_H\([1-4]\)_[0-9]*\.dat$/\1/p')
    [ -n "$g" ] || die "unexpected file name $b"
    s=$(sed -n '1s/^#[ ]*ETSIN[ ]*0\([12]\).*$/\1/p' "$f")
    [ -n "$s" ] || die "$b: first line is not a '# ETSIN 0x' header"
    key="H${g}_etsin0${s}"
    if grep -q "^$key " "$TMP/map"; then die "two raw files claim $key"; fi
    echo "$key $b" >> "$TMP/map"
    read_two_columns "$f" > "$TMP/$key.dat"
done
for key in H1_etsin01 H2_etsin01 H2_etsin02 H3_etsin01 H3_etsin02 H4_etsin01 H4_etsin02; do
    grep -q "^$key " "$TMP/map" || die "no raw file found for $key"
done

# Series-to-series scatter at gauges H2-H4: mean |H*(01) - H*(02)| on the common
# T* grid (the two raw files must share it exactly), mean signed difference,
# largest difference, and the first T* with H* > 0.01 in each series.
scatter() {  # $1 = gauge number; prints: n t0 t1 mean_abs mean_signed max_abs t_at_max arr01 arr02
    paste "$TMP/H$1_etsin01.dat" "$TMP/H$1_etsin02.dat" | awk -v g="$1" '
        {
            if (NF != 4 || $1 != $3) { printf "error: gauge H%s: ETSIN 01/02 T* grids differ (row %d)\n", g, NR > "/dev/stderr"; exit 1 }
            d = $2 - $4; a = d < 0 ? -d : d
            s += a; sd += d; n++
            if (n == 1) t0 = $1
            t1 = $1
            if (a > mx) { mx = a; tm = $1 }
            if (a1 == "" && $2 > 0.01) a1 = $1
            if (a2 == "" && $4 > 0.01) a2 = $1
        }
        END { printf "%d %g %g %.4f %.4f %.4f %.4f %.4f %.4f\n", n, t0, t1, s / n, sd / n, mx, tm, a1, a2 }'
}

gauge_x() { case $1 in 1) echo 0.300 ;; 2) echo 0.865 ;; 3) echo 1.114 ;; 4) echo 1.3625 ;; esac; }

write_water_level() {  # $1 = gauge, $2 = series (1|2)
    g=$1; s=$2; key="H${g}_etsin0${s}"
    raw=$(sed -n "s/^$key //p" "$TMP/map")
    out=$OUT/water_level_${key}.csv
    x=$(gauge_x "$g")
    set -- $(awk -v T="$TFMT" 'NR == 1 { a = $1 } { b = $1; n++ } END { printf "%d " T " " T "\n", n, a, b }' "$TMP/$key.dat")
    nrow=$1; tfirst=$2; tlast=$3
    {
        echo "# Lobovský et al. (2014), H = 300 mm dam break: water level at gauge H$g (x = $x m from the left wall), series ETSIN 0$s"
        citation
        echo "# Figure: Fig. 16 (water-level histories at gauges H1-H4), H = 300 mm."
        echo "# Series: ETSIN 0$s, one of the two experimental series of the same laboratory; one plotted curve (not a mean or a band)."
        echo "# Derived from: the Fig. 16 figure data as redistributed in the public repository TNL-Project/TNL-SPH"
        echo "#   (MIT licence), file $raw; the series was identified from that file's own '# ETSIN 0$s' header line."
        echo "# Derivation: values unchanged (tab-separated T*, H* re-printed comma-separated; T* to 7, H* to 6"
        echo "#   significant digits); no point dropped. $nrow rows, uniform dT* = 0.0190613 (300 Hz), T* = $tfirst to $tlast."
        echo "# Units: T_star = t*sqrt(g/H), t [s] from the first motion of the gate, g = 9.81 m/s^2 (consistent with"
        echo "#   the 300 Hz sampling), H = 0.3 m; H_star = h/H, h = water depth at the gauge [m]."
        if [ "$g" = 1 ]; then
            echo "# Uncertainty: only series ETSIN 01 is available at H1 (inside the reservoir; starts at H* = 1), so no"
            echo "#   series-to-series scatter can be given here; at H2-H4 the two series differ by a mean |dH*| of"
            echo "#   $SC2_MEAN, $SC3_MEAN and $SC4_MEAN respectively (see ../README.md)."
        else
            eval "m=\$SC${g}_MEAN; sd=\$SC${g}_SIGNED; mx=\$SC${g}_MAX; tm=\$SC${g}_TMAX; a1=\$SC${g}_ARR1; a2=\$SC${g}_ARR2"
            o=$((3 - s))
            echo "# Uncertainty: the other series at this gauge (water_level_H${g}_etsin0${o}.csv) differs on the common T*"
            echo "#   grid (all $nrow points) by mean |H*(01) - H*(02)| = $m (mean signed difference $sd, largest $mx at"
            echo "#   T* = $tm); first T* with H* > 0.01: ETSIN 01 $a1, ETSIN 02 $a2. Treat this scatter as the minimum"
            echo "#   experimental uncertainty of a single curve."
        fi
        echo "# columns: T_star = dimensionless time t*sqrt(g/H) [-]; H_star = dimensionless water depth h/H at the gauge [-]"
        echo "T_star,H_star"
        awk -v T="$TFMT" -v V="$VFMT" '{ printf T "," V "\n", $1, $2 }' "$TMP/$key.dat"
    } > "$out"
}

for g in 2 3 4; do
    set -- $(scatter "$g")
    [ $# -eq 9 ] || die "scatter computation failed for H$g"
    eval "SC${g}_N=\$1 SC${g}_MEAN=\$4 SC${g}_SIGNED=\$5 SC${g}_MAX=\$6 SC${g}_TMAX=\$7 SC${g}_ARR1=\$8 SC${g}_ARR2=\$9"
done

write_water_level 1 1
for g in 2 3 4; do write_water_level "$g" 1; write_water_level "$g" 2; done

# --- surge front (Fig. 12 left) ---------------------------------------------------
SF=$RAW/surge_front/ETSIN_H0.3_surge_front.txt
[ -f "$SF" ] || die "$SF not found"
read_two_columns "$SF" > "$TMP/front_raw.dat"
awk '{ print $1, $2 + 2.0 }' "$TMP/front_raw.dat" > "$TMP/front.dat"

# Least-squares straight line L* = a + b T* over T* >= lo; prints n b a T*(L* = 1.61/0.3).
fit_front() {
    awk -v lo="$1" '
        $1 >= lo { n++; st += $1; sl += $2; stt += $1 * $1; stl += $1 * $2 }
        END {
            b = (n * stl - st * sl) / (n * stt - st * st); a = (sl - b * st) / n
            printf "%d %.4f %.4f %.4f\n", n, b, a, (1.61 / 0.3 - a) / b
        }' "$TMP/front.dat"
}
set -- $(fit_front 1.0);  [ $# -eq 4 ] || die "front fit failed"; FS_N=$1 FS_SPEED=$2
set -- $(fit_front 2.0);  [ $# -eq 4 ] || die "front fit failed"; FA_N=$1 FA_SPEED=$2 FA_ARR=$4
set -- $(awk -v T="$TFMT" -v V="$VFMT" 'NR == 1 { t0 = $1; l0 = $2 } { n++; t1 = $1; l1 = $2 }
    END { printf "%d " T " " V " " T " " V "\n", n, t0, l0, t1, l1 }' "$TMP/front.dat")
FN=$1 FT0=$2 FL0=$3 FT1=$4 FL1=$5
# Gaps: steps in T* larger than 0.025 (the regular spacing is about 0.019).
set -- $(awk -v T="$TFMT" 'NR > 1 { d = $1 - p; if (d > 0.025) n++; if (d > mx) { mx = d; a = p; b = $1 } } { p = $1 }
    END { printf "%d " T " " T "\n", n, a, b }' "$TMP/front.dat")
FGAPS=$1 FGAP_A=$2 FGAP_B=$3

out=$OUT/surge_front.csv
{
    echo "# Lobovský et al. (2014), H = 300 mm dam break: surge-front (wave-tip) position on the dry bed"
    citation
    echo "# Figure: Fig. 12 (left), surge-front position, H = 300 mm, reservoir length 600 mm."
    echo "# Series: the ETSIN H = 300 mm series as plotted (a single curve)."
    echo "# Derived from: points digitised by a third party from the vector drawing of Fig. 12 of the preprint"
    echo "#   (arXiv:1308.0115), obtained from the public repository Marreonline0201/universe-status (commit 665867b,"
    echo "#   scripts/fluid-gates/lib/s38metrics.mjs, constant ETSIN300); licence of that extraction unknown, the"
    echo "#   numbers are the experiment's. Raw file ETSIN_H0.3_surge_front.txt, columns T*, X = (front distance"
    echo "#   from the gate)/H."
    echo "# Derivation: L_star = X + 2.0 (the gate is at x = 0.6 m = 2.0 H from the left wall); T* unchanged."
    echo "#   All $FN raw points kept, none dropped. The first point (T* = $FT0, L* = $FL0) is the digitised origin"
    echo "#   (tiny offset from 0, kept as is). Spacing about 0.019 in T* with $FGAPS gaps where points are missing"
    echo "#   (largest: T* = $FGAP_A to $FGAP_B). The series ends at T* = $FT1, L* = $FL1, before the front"
    echo "#   reaches the downstream wall at L* = 1.61/0.3 = 5.36667."
    echo "# Units: T_star = t*sqrt(g/H), t [s] from the first motion of the gate, H = 0.3 m;"
    echo "#   L_star = x_front/H with x_front measured from the left (reservoir) wall."
    echo "# Uncertainty: single curve, no second series, digitisation error unknown (values given to 4 decimals)."
    echo "#   Least-squares front speed dL*/dT* over T* >= 1.0 ($FS_N points) = $FS_SPEED; over T* >= 2.0 ($FA_N points)"
    echo "#   = $FA_SPEED, whose straight line reaches L* = 5.36667 at T* = $FA_ARR (extrapolated). Ritter's inviscid bound"
    echo "#   is dL*/dT* = 2."
    echo "# columns: T_star = dimensionless time t*sqrt(g/H) [-]; L_star = dimensionless front position x_front/H from the left wall [-]"
    echo "T_star,L_star"
    awk -v T="$TFMT" -v V="$VFMT" '{ printf T "," V "\n", $1, $2 }' "$TMP/front.dat"
} > "$out"

# --- pressure at S2, percentile band (Fig. 31) -----------------------------------
PF=$RAW/pressure/Fig31_Wemmenhove_sensor2_compared_graph.csv
[ -f "$PF" ] || die "$PF not found"
# The raw header line names only the three value columns ("p2.5","median",
# "p97.5"); every row has four values, the first being T*. Checked here: 4
# numeric fields, T* increasing, p2.5 <= median <= p97.5 in every row.
awk -F, '
    function isnum(s) { return s ~ /^[-+]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$/ }
    { sub(/\r$/, "") }
    NR == 1 && $0 ~ /^"/ { next }
    /^[ \t]*$/ { next }
    {
        if (NF != 4 || !isnum($1) || !isnum($2) || !isnum($3) || !isnum($4)) { printf "error: pressure line %d: not four numbers\n", NR > "/dev/stderr"; exit 1 }
        if (n > 0 && $1 + 0 <= prev) { printf "error: pressure line %d: T* not increasing\n", NR > "/dev/stderr"; exit 1 }
        if (!($2 + 0 <= $3 + 0 && $3 + 0 <= $4 + 0)) { printf "error: pressure line %d: not p2.5 <= median <= p97.5\n", NR > "/dev/stderr"; exit 1 }
        prev = $1 + 0; n++
        print $1, $2, $3, $4
    }' "$PF" > "$TMP/p.dat"
set -- $(awk -v T="$TFMT" -v V="$VFMT" '
    NR == 1 { t0 = $1 } { n++; t1 = $1; if ($3 > mx) { mx = $3; tm = $1 } if (on == "" && $3 > 0.05) on = $1 }
    END { printf "%d " T " " T " " V " " T " " T "\n", n, t0, t1, mx, tm, on }' "$TMP/p.dat")
PN=$1 PT0=$2 PT1=$3 PMAX=$4 PTMAX=$5 PON=$6
set -- $(awk -v T="$TFMT" '
    $1 < 2.0 { a = $2 < 0 ? -$2 : $2; b = $4 < 0 ? -$4 : $4; if (a > pre) pre = a; if (b > pre) pre = b }
    { w = $4 - $2; if (w > mw) { mw = w; tw = $1 } }
    END { printf "%.2g %.3g " T "\n", pre, mw, tw }' "$TMP/p.dat")
PPRE=$1 PWID=$2 PTWID=$3

out=$OUT/pressure_S2_percentiles.csv
{
    echo "# Lobovský et al. (2014), H = 300 mm dam break: pressure at sensor S2, percentile band over 100 repetitions"
    citation
    echo "# Figure: Fig. 31, pressure at sensor S2 (downstream wall x = 1.610 m, centre line, z = 15 mm above the bed,"
    echo "#   sensor face 4.2 mm); the experimental band of that figure only."
    echo "# Series: 100 repetitions of the H = 300 mm experiment; P* at the 2.5 % percentile, the median and the"
    echo "#   97.5 % percentile over the repetitions at each plotted instant."
    echo "# Derived from: the figure data as redistributed in the public repository sanguinariojoe/aquagpusph"
    echo "#   (GPL-3.0; the experimenters' group), file Fig31_Wemmenhove_sensor2_compared_graph.csv."
    echo "# Derivation: values unchanged, re-printed (T* to 7, P* to 6 significant digits); no row dropped. The raw"
    echo "#   header line names only three columns (\"p2.5\",\"median\",\"p97.5\") while every row has four values;"
    echo "#   the first is T* (uniform dT* = 2.8592e-4, i.e. 20 kHz) and the order p2.5 <= median <= p97.5 holds in"
    echo "#   every row. $PN rows, T* = $PT0 to $PT1."
    echo "# Units: T_star = t*sqrt(g/H), g = 9.81 m/s^2, H = 0.3 m (time origin as in the figure); P_star = p/(rho g H),"
    echo "#   rho g H = 997*9.81*0.3 Pa = 2934 Pa = 29.34 mbar if rho = 997 kg/m^3 (water at about 25 C)."
    echo "# Uncertainty: the band itself is the run-to-run scatter (its width reaches $PWID at T* = $PTWID). Before the"
    echo "#   impact (T* < 2) the band stays within +-$PPRE (sensor offset/noise). The median first exceeds"
    echo "#   P* = 0.05 at T* = $PON and peaks at P* = $PMAX at T* = $PTMAX."
    echo "# columns: T_star = dimensionless time [-]; P_star_p2_5 = 2.5 % percentile of p/(rho g H) [-]; P_star_median = median of p/(rho g H) [-]; P_star_p97_5 = 97.5 % percentile of p/(rho g H) [-]"
    echo "T_star,P_star_p2_5,P_star_median,P_star_p97_5"
    awk -v T="$TFMT" -v V="$VFMT" '{ printf T "," V "," V "," V "\n", $1, $2, $3, $4 }' "$TMP/p.dat"
} > "$out"

# --- peak pressure per sensor, percentiles over 100 runs (Table 2) ---------------
KF=$RAW/pressure/Lobovsky2014_Table2_H300_peak_pressure_percentiles.txt
[ -f "$KF" ] || die "$KF not found"
# Raw rows: z_mm median_mbar p2.5_mbar p97.5_mbar, one per sensor, z increasing (S1 ... S4). Checked here: four
# numbers, p2.5 <= median <= p97.5, four rows. P* = p/(rho g H) with rho g H = 997*9.81*0.3 Pa = 29.34171 mbar,
# the normalisation the transcription's own script uses.
awk '
    function isnum(s) { return s ~ /^[-+]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$/ }
    /^#/ { next }
    /^[ \t\r]*$/ { next }
    {
        if (NF != 4 || !isnum($1) || !isnum($2) || !isnum($3) || !isnum($4)) { printf "error: peak line %d: not four numbers\n", NR > "/dev/stderr"; exit 1 }
        if (!($3 + 0 <= $2 + 0 && $2 + 0 <= $4 + 0)) { printf "error: peak line %d: not p2.5 <= median <= p97.5\n", NR > "/dev/stderr"; exit 1 }
        n++; print "S" n, $1, $2, $3, $4
    }
    END { if (n != 4) { printf "error: %d peak rows, expected 4 (S1-S4)\n", n > "/dev/stderr"; exit 1 } }' "$KF" > "$TMP/peaks.dat"
out=$OUT/pressure_peak_percentiles.csv
{
    echo "# Lobovský et al. (2014), H = 300 mm dam break: peak pressure of the first impact per sensor, percentiles over 100 runs"
    citation
    echo "# Table: Table 2 of the paper, H = 300 mm series; sensors S1-S4 on the downstream wall (x = 1.610 m), centre line,"
    echo "#   at z = 3, 15, 30, 80 mm above the bed, sensing face 4.2 mm."
    echo "# Derived from: the transcription in the public repository wi-re/warpSPH (scripts/probe_acsphDambreakLobovsky.py"
    echo "#   @ b471cf92, list _LOBOVSKY_MBAR), file Lobovsky2014_Table2_H300_peak_pressure_percentiles.txt; NOT checked"
    echo "#   against the paper itself."
    echo "# Derivation: mbar values unchanged; P* = p/(rho g H) with rho g H = 997*9.81*0.3 Pa = 29.34171 mbar (water at"
    echo "#   about 25 C, the normalisation of the transcription's own script)."
    echo "# Uncertainty: the percentiles are the run-to-run scatter of the peak over the 100 repetitions."
    echo "# columns: sensor = name [-]; z_mm = height of the sensor's centre above the bed [mm]; peak_median_mbar, peak_p2_5_mbar, peak_p97_5_mbar = median, 2.5 % and 97.5 % percentiles of the peak pressure [mbar]; P_star_median, P_star_p2_5, P_star_p97_5 = the same divided by rho g H [-]"
    echo "sensor,z_mm,peak_median_mbar,peak_p2_5_mbar,peak_p97_5_mbar,P_star_median,P_star_p2_5,P_star_p97_5"
    awk -v V="$VFMT" '{ k = 29.34171; printf "%s," V "," V "," V "," V "," V "," V "," V "\n", $1, $2, $3, $4, $5, $3 / k, $4 / k, $5 / k }' "$TMP/peaks.dat"
} > "$out"

for f in "$OUT"/*.csv; do mv "$f" "$DEST/"; done

# --- summary for ../README.md ------------------------------------------------------
echo "raw-file series (from each file's own header):"
sed 's/^/  /' "$TMP/map"
for g in 2 3 4; do
    eval "echo \"H$g ETSIN 01 vs 02: n=\$SC${g}_N mean|dH*|=\$SC${g}_MEAN mean(01-02)=\$SC${g}_SIGNED max|dH*|=\$SC${g}_MAX at T*=\$SC${g}_TMAX; first H*>0.01: 01 \$SC${g}_ARR1, 02 \$SC${g}_ARR2\""
done
echo "front: $FN points, T* $FT0..$FT1; LSQ dL*/dT* over T*>=1.0: $FS_SPEED ($FS_N points); over T*>=2.0: $FA_SPEED ($FA_N points), L*=5.36667 at T*=$FA_ARR"
echo "pressure S2: $PN rows, T* $PT0..$PT1; median > 0.05 from T*=$PON; median peak $PMAX at T*=$PTMAX"
