<!-- Every joint held straight: the robot should not move. -->
<genotype version="1">
  <horizontal>
    <const value="0.0"/>
  </horizontal>
  <vertical>
    <const value="0.0"/>
  </vertical>
</genotype>
