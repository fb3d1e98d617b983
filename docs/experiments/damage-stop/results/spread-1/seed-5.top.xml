<population size="6">
  <genotype version="1" fitness="178.06629055382697" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sin>
              <const value="1.3532737594188071"/>
            </sin>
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
        <adf/>
        <pi/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="176.4581568351247" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <const value="1.1219116866660848"/>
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
        <adf/>
        <pi/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="176.22262256015665" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sin>
              <const value="1.4560758917793724"/>
            </sin>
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
        <adf/>
        <pi/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="175.65490376224523" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sub>
              <pi/>
              <pi/>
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
        <adf/>
        <pi/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="175.48285251453487" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sin>
              <const value="0.7427194345546417"/>
            </sin>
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
        <adf/>
        <mul>
          <pi/>
          <const value="1.6672044477962646"/>
        </mul>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="175.05561923169736" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sin>
              <const value="0.7427194345546417"/>
            </sin>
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
        <adf/>
        <pi/>
      </mul>
    </vertical>
  </genotype>
</population>
