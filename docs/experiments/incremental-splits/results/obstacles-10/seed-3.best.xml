<genotype version="1" fitness="290.5640749693702" generation="70" gait="tumbling" sidewinding_index="0.9861">
  <horizontal>
    <cos>
      <add>
        <time/>
        <sub>
          <add>
            <time/>
            <sub>
              <add>
                <time/>
                <sub>
                  <add>
                    <time/>
                    <sub>
                      <add>
                        <time/>
                        <sub>
                          <add>
                            <time/>
                            <sub>
                              <add>
                                <time/>
                                <mul>
                                  <segment/>
                                  <const value="0.795047422120015"/>
                                </mul>
                              </add>
                              <const value="0.6196869915024783"/>
                            </sub>
                          </add>
                          <const value="0.6196869915024783"/>
                        </sub>
                      </add>
                      <const value="0.6196869915024783"/>
                    </sub>
                  </add>
                  <const value="0.6196869915024783"/>
                </sub>
              </add>
              <const value="0.6196869915024783"/>
            </sub>
          </add>
          <const value="0.6196869915024783"/>
        </sub>
      </add>
    </cos>
  </horizontal>
  <vertical>
    <add>
      <const value="1.7906884145747621"/>
      <add>
        <div>
          <pi/>
          <adf/>
        </div>
        <cos>
          <cos>
            <mul>
              <const value="0.6131528213810633"/>
              <adf/>
            </mul>
          </cos>
        </cos>
      </add>
    </add>
  </vertical>
</genotype>
