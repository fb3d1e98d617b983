<population size="6">
  <genotype version="1" fitness="100.3513540067102">
    <horizontal>
      <div>
        <const value="1.3645051178097525"/>
        <cos>
          <add>
            <div>
              <pi/>
              <const value="0.5866648221029371"/>
            </div>
            <sub>
              <mul>
                <segment/>
                <const value="0.6609162740595373"/>
              </mul>
              <mul>
                <const value="1.333295641928481"/>
                <time/>
              </mul>
            </sub>
          </add>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="72.92931371159108">
    <horizontal>
      <mul>
        <mul>
          <const value="1.333295641928481"/>
          <time/>
        </mul>
        <div>
          <div>
            <const value="1.2530403568792643"/>
            <time/>
          </div>
          <div>
            <const value="1.3645051178097525"/>
            <cos>
              <add>
                <div>
                  <pi/>
                  <const value="0.5866648221029371"/>
                </div>
                <sub>
                  <mul>
                    <segment/>
                    <const value="0.6609162740595373"/>
                  </mul>
                  <mul>
                    <const value="1.333295641928481"/>
                    <time/>
                  </mul>
                </sub>
              </add>
            </cos>
          </div>
        </div>
      </mul>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="68.61980354785872">
    <horizontal>
      <div>
        <const value="0.5343910722195229"/>
        <cos>
          <add>
            <div>
              <pi/>
              <const value="0.5866648221029371"/>
            </div>
            <sub>
              <mul>
                <segment/>
                <const value="0.6609162740595373"/>
              </mul>
              <mul>
                <const value="0.9533844286903146"/>
                <time/>
              </mul>
            </sub>
          </add>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="67.80616427456978">
    <horizontal>
      <cos>
        <add>
          <div>
            <add>
              <segment/>
              <pi/>
            </add>
            <const value="0.5866648221029371"/>
          </div>
          <sub>
            <mul>
              <segment/>
              <const value="0.6609162740595373"/>
            </mul>
            <mul>
              <const value="0.9533844286903146"/>
              <time/>
            </mul>
          </sub>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <div>
            <cos>
              <mul>
                <const value="1.6034218508221405"/>
                <adf/>
              </mul>
            </cos>
            <adf/>
          </div>
          <add>
            <pi/>
            <const value="0.654341093741335"/>
          </add>
        </mul>
        <add>
          <mul>
            <cos>
              <add>
                <time/>
                <adf/>
              </add>
            </cos>
            <add>
              <const value="0.9646866027599448"/>
              <const value="1.3716175430595048"/>
            </add>
          </mul>
          <mul>
            <time/>
            <segment/>
          </mul>
        </add>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="65.39093664359349">
    <horizontal>
      <div>
        <const value="1.3645051178097525"/>
        <cos>
          <add>
            <div>
              <time/>
              <time/>
            </div>
            <sub>
              <mul>
                <segment/>
                <const value="0.6609162740595373"/>
              </mul>
              <mul>
                <const value="1.333295641928481"/>
                <time/>
              </mul>
            </sub>
          </add>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <sin>
        <div>
          <adf/>
          <segment/>
        </div>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="65.34928584434246">
    <horizontal>
      <div>
        <const value="1.3645051178097525"/>
        <cos>
          <add>
            <div>
              <pi/>
              <const value="0.5866648221029371"/>
            </div>
            <sub>
              <mul>
                <segment/>
                <const value="0.6609162740595373"/>
              </mul>
              <mul>
                <const value="1.333295641928481"/>
                <time/>
              </mul>
            </sub>
          </add>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <sin>
        <div>
          <adf/>
          <segment/>
        </div>
      </sin>
    </vertical>
  </genotype>
</population>
