# budget-rows.awk: one row of the budget's table (figures/budget.mk,
# budget_rows). Reads the number's own reading (OWN.tsv) first, for its own
# error and its value from all runs by the current code, then the shift file,
# whose "# code" line names the versions that made it; prints the row of
# quantity q: values to 5 significant digits, shifts to 3, errors to 2.
#   awk -F'\t' -v OFS='\t' -v n=NUMBER -v c=CHOICE -v k=KIND -v q=QUANTITY -f budget-rows.awk OWN.tsv SHIFT.tsv
FNR == NR { if ($1 == q) { own = $7; value = $2 }; next }
/^# code / { code = substr($0, 8) }
$1 == q {
    $7 = own
    for (i = 2; i <= 7; i++) if (i != 6 && $i != "NaN") $i = sprintf(i <= 3 ? "%.5g" : i == 4 ? "%.3g" : "%.2g", $i)
    $1 = n OFS c OFS k
    print $0, value == "NaN" ? value : sprintf("%.5g", value), code
}
