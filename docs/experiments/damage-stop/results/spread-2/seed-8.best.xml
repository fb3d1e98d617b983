<genotype version="1" fitness="244.26542513818723" generation="18" gait="tumbling" sidewinding_index="0.9638">
  <horizontal>
    <sin>
      <sub>
        <div>
          <time/>
          <cos>
            <const value="1.3532737594188071"/>
          </cos>
        </div>
        <sub>
          <time/>
          <mul>
            <segment/>
            <const value="0.6702332463831351"/>
          </mul>
        </sub>
      </sub>
    </sin>
  </horizontal>
  <vertical>
    <sin>
      <sub>
        <adf/>
        <pi/>
      </sub>
    </sin>
  </vertical>
</genotype>
