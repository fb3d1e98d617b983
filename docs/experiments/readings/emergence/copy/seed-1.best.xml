<genotype version="1" fitness="257.30004703333884" generation="54" gait="rolling" sidewinding_index="0.9952">
  <horizontal>
    <div>
      <sin>
        <mul>
          <div>
            <time/>
            <const value="1.9889888966306428"/>
          </div>
          <add>
            <add>
              <pi/>
              <time/>
            </add>
            <pi/>
          </add>
        </mul>
      </sin>
      <time/>
    </div>
  </horizontal>
  <vertical>
    <mul>
      <adf/>
      <const value="1.4817830256231925"/>
    </mul>
  </vertical>
</genotype>
