<sweep>
  <base>tiny_dp.xml</base>
  <parameter path="scene/ice/thickness_m"><values>0.05 abc</values></parameter>
</sweep>
