<population size="6">
  <genotype version="1" fitness="176.51610768248307" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sub>
              <const value="1.620001275366973"/>
              <const value="1.3532737594188071"/>
            </sub>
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
        <mul>
          <pi/>
          <adf/>
        </mul>
        <sub>
          <add>
            <const value="1.4084853944845432"/>
            <sin>
              <const value="0.34122282392395764"/>
            </sin>
          </add>
          <sin>
            <pi/>
          </sin>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="176.23345246131814" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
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
          <div>
            <pi/>
            <const value="0.32979335224313133"/>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <pi/>
        <adf/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="176.11402856045572" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <const value="1.6738288323836026"/>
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
        <pi/>
        <adf/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="175.82712193385257" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sub>
              <const value="1.620001275366973"/>
              <const value="1.3532737594188071"/>
            </sub>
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
        <pi/>
        <adf/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="175.81375481221906" gait="sidewinding">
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
        <mul>
          <pi/>
          <adf/>
        </mul>
        <sub>
          <div>
            <const value="1.4159596372639005"/>
            <const value="0.8210362094344625"/>
          </div>
          <cos>
            <const value="1.047170956509076"/>
          </cos>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="175.31242035239367" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <const value="1.6738288323836026"/>
            <segment/>
          </sub>
          <div>
            <add>
              <time/>
              <sin>
                <div>
                  <pi/>
                  <const value="0.32979335224313133"/>
                </div>
              </sin>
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
        <pi/>
        <adf/>
      </mul>
    </vertical>
  </genotype>
</population>
