<genotype version="1" fitness="109.6791997524063" generation="21" gait="rolling" sidewinding_index="0.9965">
  <horizontal>
    <sin>
      <add>
        <sub>
          <add>
            <mul>
              <pi/>
              <div>
                <time/>
                <const value="1.271994687468961"/>
              </div>
            </mul>
            <mul>
              <time/>
              <pi/>
            </mul>
          </add>
          <time/>
        </sub>
        <div>
          <time/>
          <const value="1.271994687468961"/>
        </div>
      </add>
    </sin>
  </horizontal>
  <vertical>
    <mul>
      <adf/>
      <const value="0.5865597836000342"/>
    </mul>
  </vertical>
</genotype>
