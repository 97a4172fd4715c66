<sweep>
  <base>tiny_dp.xml</base>
  <parameter path="scene/ice/thicknes_m"><values>0.05 0.06</values></parameter>
</sweep>
