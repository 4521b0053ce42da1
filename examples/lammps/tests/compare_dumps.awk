# Compares two LAMMPS dumps of `id x y fx fy fz tqx tqy tqz` (sorted by id, same steps).
#   awk -v cols=FIRST-LAST -f compare_dumps.awk A B
# Prints: the largest |a - b| over the columns, the largest |a| there, their ratio, and the
# number of rows compared. Columns are counted in the ATOMS line (fx = 4).
function rows(file, store,    line, n, in_atoms, key, step, f) {
  n = 0; in_atoms = 0
  while ((getline line < file) > 0) {
    if (line ~ /^ITEM: TIMESTEP/) { getline step < file; in_atoms = 0; continue }
    if (line ~ /^ITEM: ATOMS/) { in_atoms = 1; continue }
    if (line ~ /^ITEM:/) { in_atoms = 0; continue }
    if (!in_atoms) continue
    split(line, f, " ")
    key = step " " f[1]
    store[key] = line
    n++
  }
  close(file)
  return n
}
BEGIN {
  split(cols, c, "-")
  na = rows(ARGV[1], A); nb = rows(ARGV[2], B)
  if (na != nb || na == 0) { printf "rows differ: %d vs %d\n", na, nb; exit 2 }
  maxd = 0; maxa = 0
  for (k in A) {
    if (!(k in B)) { print "missing row " k; exit 2 }
    split(A[k], a, " "); split(B[k], b, " ")
    for (i = c[1]; i <= c[2]; i++) {
      d = a[i] - b[i]; if (d < 0) d = -d
      v = a[i]; if (v < 0) v = -v
      if (d > maxd) maxd = d
      if (v > maxa) maxa = v
    }
  }
  printf "%.6e %.6e %.6e %d\n", maxd, maxa, (maxa > 0 ? maxd / maxa : 0), na
  exit 0
}
