<sweep>
  <base>tiny_dp.xml</base>
  <parameter path="scene/ice/thickness_m"><values>thick thin</values></parameter>
</sweep>
