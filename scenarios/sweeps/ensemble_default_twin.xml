<?xml version="1.0"?>
<!-- The chaos yardstick of ensemble_default_pgs.xml: the same 10 seeds at the default tolerance 0.003, with the
     model started 1 micrometre further along x (x = 4.500001 m instead of 4.5 m). The change is physically
     nothing; how far it moves the loads is how far chaos alone moves them, the floor below which a
     tolerance change cannot be resolved by this ensemble (docs/solver.md). -->
<sweep>
  <base>default</base>
  <parameter path="simulation/solver"><values>pgs</values></parameter>
  <parameter path="simulation/solver_tolerance"><values>0.003</values></parameter>
  <parameter path="scene/vessel/initial_position_m@x"><values>4.500001</values></parameter>
  <parameter path="simulation/seed"><values>1 2 3 4 5 6 7 8 9 10</values></parameter>
  <combine>grid</combine>
  <steps>3000</steps>
  <threads_per_run>1</threads_per_run>
</sweep>
