<genotype version="1" fitness="132.12395055298074" generation="22" gait="sidewinding" sidewinding_index="0.9658">
  <horizontal>
    <cos>
      <sub>
        <mul>
          <pi/>
          <time/>
        </mul>
        <sub>
          <const value="1.2867994992571314"/>
          <segment/>
        </sub>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <sin>
      <mul>
        <adf/>
        <const value="1.2809156150172087"/>
      </mul>
    </sin>
  </vertical>
</genotype>
