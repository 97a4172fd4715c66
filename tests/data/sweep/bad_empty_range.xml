<sweep>
  <base>tiny_dp.xml</base>
  <parameter path="scene/ice_field/concentration"><range from="0.9" to="0.6" step="0.1"/></parameter>
</sweep>
