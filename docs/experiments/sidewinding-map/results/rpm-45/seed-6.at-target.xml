<genotype version="1" fitness="100.56211974142354" generation="12" gait="rolling" sidewinding_index="0.9752">
  <horizontal>
    <div>
      <sin>
        <mul>
          <pi/>
          <time/>
        </mul>
      </sin>
      <mul>
        <sin>
          <segment/>
        </sin>
        <mul>
          <segment/>
          <const value="0.22541374372494682"/>
        </mul>
      </mul>
    </div>
  </horizontal>
  <vertical>
    <div>
      <segment/>
      <adf/>
    </div>
  </vertical>
</genotype>
