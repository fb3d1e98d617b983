<population size="6">
  <genotype version="1" fitness="154.28673092266675" gait="sidewinding">
    <horizontal>
      <sin>
        <mul>
          <add>
            <sub>
              <div>
                <time/>
                <const value="0.6098456747951388"/>
              </div>
              <div>
                <segment/>
                <pi/>
              </div>
            </sub>
            <add>
              <time/>
              <segment/>
            </add>
          </add>
          <add>
            <cos>
              <mul>
                <const value="1.1061965940414746"/>
                <const value="0.5412447650023362"/>
              </mul>
            </cos>
            <cos>
              <div>
                <pi/>
                <pi/>
              </div>
            </cos>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <time/>
          <adf/>
        </mul>
        <div>
          <cos>
            <time/>
          </cos>
          <add>
            <const value="1.8197552222891589"/>
            <adf/>
          </add>
        </div>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="111.76135883931026" gait="sidewinding">
    <horizontal>
      <sin>
        <mul>
          <add>
            <sub>
              <div>
                <time/>
                <const value="0.6098456747951388"/>
              </div>
              <div>
                <segment/>
                <const value="1.418303920603997"/>
              </div>
            </sub>
            <add>
              <sin>
                <pi/>
              </sin>
              <sin>
                <const value="0.008282806419498856"/>
              </sin>
            </add>
          </add>
          <add>
            <cos>
              <cos>
                <sin>
                  <div>
                    <const value="0.42895806665618497"/>
                    <const value="1.3395409193087704"/>
                  </div>
                </sin>
              </cos>
            </cos>
            <cos>
              <div>
                <pi/>
                <pi/>
              </div>
            </cos>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <mul>
          <const value="1.2209691658625996"/>
          <adf/>
        </mul>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="88.56558861245622" gait="sidewinding">
    <horizontal>
      <sin>
        <mul>
          <add>
            <sub>
              <div>
                <time/>
                <const value="0.6098456747951388"/>
              </div>
              <div>
                <segment/>
                <const value="1.418303920603997"/>
              </div>
            </sub>
            <add>
              <sin>
                <pi/>
              </sin>
              <sin>
                <const value="0.008282806419498856"/>
              </sin>
            </add>
          </add>
          <add>
            <cos>
              <mul>
                <const value="1.1061965940414746"/>
                <const value="0.5412447650023362"/>
              </mul>
            </cos>
            <cos>
              <div>
                <pi/>
                <pi/>
              </div>
            </cos>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="85.77132607193863" gait="sidewinding">
    <horizontal>
      <sin>
        <mul>
          <add>
            <sub>
              <div>
                <time/>
                <const value="0.6098456747951388"/>
              </div>
              <div>
                <segment/>
                <const value="1.418303920603997"/>
              </div>
            </sub>
            <add>
              <sin>
                <pi/>
              </sin>
              <sin>
                <const value="0.008282806419498856"/>
              </sin>
            </add>
          </add>
          <add>
            <cos>
              <mul>
                <const value="1.1061965940414746"/>
                <const value="0.5412447650023362"/>
              </mul>
            </cos>
            <cos>
              <div>
                <pi/>
                <pi/>
              </div>
            </cos>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <sin>
          <adf/>
        </sin>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="79.36082436714469" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <add>
            <sub>
              <div>
                <time/>
                <const value="0.6098456747951388"/>
              </div>
              <div>
                <segment/>
                <pi/>
              </div>
            </sub>
            <add>
              <sin>
                <pi/>
              </sin>
              <sin>
                <const value="0.008282806419498856"/>
              </sin>
            </add>
          </add>
          <add>
            <cos>
              <mul>
                <const value="1.1061965940414746"/>
                <const value="0.5412447650023362"/>
              </mul>
            </cos>
            <cos>
              <div>
                <pi/>
                <pi/>
              </div>
            </cos>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <time/>
          <adf/>
        </mul>
        <div>
          <cos>
            <time/>
          </cos>
          <add>
            <const value="1.8197552222891589"/>
            <adf/>
          </add>
        </div>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="68.58014469915709" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <add>
            <sub>
              <div>
                <time/>
                <const value="0.6098456747951388"/>
              </div>
              <div>
                <segment/>
                <const value="1.418303920603997"/>
              </div>
            </sub>
            <add>
              <sin>
                <pi/>
              </sin>
              <sin>
                <const value="0.008282806419498856"/>
              </sin>
            </add>
          </add>
          <add>
            <cos>
              <mul>
                <cos>
                  <cos>
                    <div>
                      <pi/>
                      <mul>
                        <time/>
                        <time/>
                      </mul>
                    </div>
                  </cos>
                </cos>
                <const value="0.5412447650023362"/>
              </mul>
            </cos>
            <cos>
              <div>
                <pi/>
                <pi/>
              </div>
            </cos>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <time/>
          <adf/>
        </mul>
        <div>
          <cos>
            <segment/>
          </cos>
          <mul>
            <const value="1.169215463658912"/>
            <adf/>
          </mul>
        </div>
      </sub>
    </vertical>
  </genotype>
</population>
