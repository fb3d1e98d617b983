<genotype version="1" fitness="206.13908697801105" generation="72" gait="sidewinding" sidewinding_index="0.973">
  <horizontal>
    <sin>
      <sub>
        <sub>
          <sub>
            <sub>
              <sub>
                <time/>
                <cos>
                  <pi/>
                </cos>
              </sub>
              <add>
                <mul>
                  <sub>
                    <const value="0.6086050753125811"/>
                    <const value="1.6370972752554476"/>
                  </sub>
                  <segment/>
                </mul>
                <add>
                  <cos>
                    <sin>
                      <pi/>
                    </sin>
                  </cos>
                  <const value="1.5470099482536226"/>
                </add>
              </add>
            </sub>
            <div>
              <mul>
                <pi/>
                <mul>
                  <pi/>
                  <mul>
                    <const value="1.517632940861002"/>
                    <sin>
                      <const value="0.5412440272455608"/>
                    </sin>
                  </mul>
                </mul>
              </mul>
              <pi/>
            </div>
          </sub>
          <add>
            <mul>
              <sub>
                <const value="0.6086050753125811"/>
                <cos>
                  <pi/>
                </cos>
              </sub>
              <segment/>
            </mul>
            <add>
              <cos>
                <sin>
                  <sub>
                    <mul>
                      <mul>
                        <time/>
                        <const value="0.0707006584397456"/>
                      </mul>
                      <segment/>
                    </mul>
                    <add>
                      <mul>
                        <sub>
                          <const value="0.6086050753125811"/>
                          <const value="1.6370972752554476"/>
                        </sub>
                        <segment/>
                      </mul>
                      <add>
                        <cos>
                          <sin>
                            <pi/>
                          </sin>
                        </cos>
                        <const value="1.5470099482536226"/>
                      </add>
                    </add>
                  </sub>
                </sin>
              </cos>
              <const value="1.5470099482536226"/>
            </add>
          </add>
        </sub>
        <div>
          <sub>
            <div>
              <time/>
              <const value="0.11285530692676415"/>
            </div>
            <add>
              <div>
                <time/>
                <const value="0.11285530692676415"/>
              </div>
              <time/>
            </add>
          </sub>
          <const value="0.2631431173538896"/>
        </div>
      </sub>
    </sin>
  </horizontal>
  <vertical>
    <div>
      <adf/>
      <time/>
    </div>
  </vertical>
</genotype>
