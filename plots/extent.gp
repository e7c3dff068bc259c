# The extent of the positive, finite values of EXPR over every file in FILES
# (a space-separated list of CSV files with a header line), into extent_lo
# and extent_hi (1e300 and 0 when there is none): the range a log axis needs.
# Resets the x and y ranges to autoscale (stats filters by them): call it
# before setting ranges.
#   call plots_dir."/extent.gp" "a/errors.csv b/errors.csv" 'column("L1")'
ex_files = ARG1
ex_expr = ARG2
extent_lo = 1e300; extent_hi = 0
set autoscale xy
do for [ex_f in ex_files] {
  undefine STATS_records
  stats ex_f using (ex_v = @ex_expr, ex_v > 0 && ex_v < 1e300 ? ex_v : 1/0) nooutput
  # No valid value: stats warns and leaves STATS_records undefined.
  if (exists("STATS_records") && STATS_records > 0) {
    extent_lo = STATS_min < extent_lo ? STATS_min : extent_lo
    extent_hi = STATS_max > extent_hi ? STATS_max : extent_hi
  }
}
