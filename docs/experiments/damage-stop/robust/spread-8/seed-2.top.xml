<population size="6">
  <genotype version="1" fitness="109.6791997524063" gait="rolling">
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
  <genotype version="1" fitness="79.4806800277342" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <sub>
                <add>
                  <time/>
                  <time/>
                </add>
                <mul>
                  <const value="0.7427194345546417"/>
                  <segment/>
                </mul>
              </sub>
              <div>
                <time/>
                <cos>
                  <const value="1.4661089754538856"/>
                </cos>
              </div>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <adf/>
          <const value="0.5865597836000342"/>
        </mul>
        <const value="0.5865597836000342"/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="77.03531434834733" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <const value="1.8561762467499403"/>
          <add>
            <time/>
            <add>
              <sub>
                <add>
                  <sub>
                    <add>
                      <mul>
                        <pi/>
                        <div>
                          <time/>
                          <const value="1.541320458967959"/>
                        </div>
                      </mul>
                      <mul>
                        <const value="0.5852426829227912"/>
                        <pi/>
                      </mul>
                    </add>
                    <const value="1.170827074053927"/>
                  </sub>
                  <const value="0.5761830715610756"/>
                </add>
                <mul>
                  <const value="0.7427194345546417"/>
                  <segment/>
                </mul>
              </sub>
              <div>
                <time/>
                <cos>
                  <const value="1.4661089754538856"/>
                </cos>
              </div>
            </add>
          </add>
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
  <genotype version="1" fitness="74.58107311829225" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <mul>
              <time/>
              <pi/>
            </mul>
            <mul>
              <time/>
              <pi/>
            </mul>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <adf/>
          <const value="0.5865597836000342"/>
        </mul>
        <const value="0.5865597836000342"/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="74.26298907557464" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <mul>
            <const value="1.9581104448851177"/>
            <time/>
          </mul>
          <mul>
            <time/>
            <pi/>
          </mul>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <mul>
          <adf/>
          <const value="0.5865597836000342"/>
        </mul>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="56.9174533589325" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <sub>
            <add>
              <sin>
                <mul>
                  <cos>
                    <pi/>
                  </cos>
                  <sin>
                    <time/>
                  </sin>
                </mul>
              </sin>
              <add>
                <time/>
                <add>
                  <const value="0.6986665603419586"/>
                  <time/>
                </add>
              </add>
            </add>
            <mul>
              <const value="0.7427194345546417"/>
              <segment/>
            </mul>
          </sub>
          <div>
            <time/>
            <cos>
              <const value="1.4661089754538856"/>
            </cos>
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
</population>
