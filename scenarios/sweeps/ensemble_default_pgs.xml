<?xml version="1.0"?>
<!-- Load convergence of the default scenario with a larger ensemble (docs/solver.md, "Convergence study",
     default): PGS at the default tolerance 0.003 and at its half and quarter, 20 seeds of <simulation><seed>
     each. With 3 seeds the seed scatter of the mean load (about 10 %) hid a 2 % move; run with
     ensemble_default_twin.xml, which measures what chaos alone moves. tools/solver_convergence.py
     OUT/ensemble_default_* prints the paired comparison. -->
<sweep>
  <base>default</base>
  <parameter path="simulation/solver"><values>pgs</values></parameter>
  <parameter path="simulation/solver_tolerance"><values>0.003 0.0015 0.00075</values></parameter>
  <parameter path="simulation/seed"><values>1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20</values></parameter>
  <combine>grid</combine>
  <steps>3000</steps>
  <threads_per_run>1</threads_per_run>
</sweep>
