<population size="6">
  <genotype version="1" fitness="170.96544101820703" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <pi/>
            <segment/>
          </sub>
          <div>
            <time/>
            <cos>
              <const value="1.3532737594188071"/>
            </cos>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <const value="1.427428642879849"/>
        <div>
          <adf/>
          <cos>
            <const value="1.9689629057762017"/>
          </cos>
        </div>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="164.48948627872318" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <pi/>
            <segment/>
          </sub>
          <div>
            <add>
              <time/>
              <pi/>
            </add>
            <cos>
              <const value="1.3532737594188071"/>
            </cos>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <sub>
          <pi/>
          <adf/>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="164.22119526772738" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <pi/>
            <segment/>
          </sub>
          <div>
            <time/>
            <cos>
              <const value="1.3532737594188071"/>
            </cos>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <add>
          <const value="1.8878743545413177"/>
          <time/>
        </add>
        <mul>
          <const value="0.40958019566190296"/>
          <adf/>
        </mul>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="164.08617831171134" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sin>
              <pi/>
            </sin>
            <sub>
              <segment/>
              <const value="1.6625826078397936"/>
            </sub>
          </sub>
          <div>
            <time/>
            <cos>
              <const value="1.3532737594188071"/>
            </cos>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <const value="0.1125780529114413"/>
          <mul>
            <time/>
            <adf/>
          </mul>
        </mul>
        <sub>
          <add>
            <time/>
            <segment/>
          </add>
          <add>
            <sub>
              <mul>
                <const value="0.2235579647278254"/>
                <adf/>
              </mul>
              <add>
                <pi/>
                <div>
                  <segment/>
                  <time/>
                </div>
              </add>
            </sub>
            <sub>
              <adf/>
              <mul>
                <sin>
                  <time/>
                </sin>
                <sub>
                  <time/>
                  <adf/>
                </sub>
              </mul>
            </sub>
          </add>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="163.58152190739796" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <pi/>
            <segment/>
          </sub>
          <div>
            <add>
              <time/>
              <pi/>
            </add>
            <cos>
              <const value="1.3532737594188071"/>
            </cos>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <sub>
          <add>
            <time/>
            <const value="0.8343400972806976"/>
          </add>
          <sin>
            <div>
              <segment/>
              <sub>
                <const value="0.7525708359855656"/>
                <div>
                  <segment/>
                  <const value="0.5363918931586984"/>
                </div>
              </sub>
            </div>
          </sin>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="163.39416675133407" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <pi/>
            <segment/>
          </sub>
          <div>
            <time/>
            <cos>
              <const value="1.3532737594188071"/>
            </cos>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <add>
          <const value="1.8545140541471508"/>
          <time/>
        </add>
        <mul>
          <const value="0.40958019566190296"/>
          <adf/>
        </mul>
      </mul>
    </vertical>
  </genotype>
</population>
