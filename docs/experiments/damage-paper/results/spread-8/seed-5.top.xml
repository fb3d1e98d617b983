<population size="6">
  <genotype version="1" fitness="81.08491396836119" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <const value="0.8222670566925059"/>
              <add>
                <time/>
                <add>
                  <time/>
                  <add>
                    <pi/>
                    <const value="0.9051325054108186"/>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <add>
            <cos>
              <const value="1.3209380037964829"/>
            </cos>
            <add>
              <segment/>
              <time/>
            </add>
          </add>
          <mul>
            <pi/>
            <const value="1.8399068597408592"/>
          </mul>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="81.08491396836119" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <const value="0.8222670566925059"/>
              <add>
                <time/>
                <add>
                  <time/>
                  <add>
                    <pi/>
                    <const value="0.9051325054108186"/>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <segment/>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="81.08491396836119" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <const value="0.8222670566925059"/>
              <add>
                <time/>
                <add>
                  <time/>
                  <add>
                    <pi/>
                    <const value="0.9051325054108186"/>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <add>
            <cos>
              <cos>
                <const value="0.6199731037606657"/>
              </cos>
            </cos>
            <add>
              <segment/>
              <time/>
            </add>
          </add>
          <mul>
            <pi/>
            <const value="1.8399068597408592"/>
          </mul>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="81.08491396836119" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <const value="0.8222670566925059"/>
              <add>
                <time/>
                <add>
                  <time/>
                  <add>
                    <pi/>
                    <const value="0.9051325054108186"/>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <cos>
            <cos>
              <sub>
                <const value="1.447360879033328"/>
                <cos>
                  <const value="1.3209380037964829"/>
                </cos>
              </sub>
            </cos>
          </cos>
          <sub>
            <const value="1.447360879033328"/>
            <cos>
              <const value="1.3209380037964829"/>
            </cos>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="81.08491396836119" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <const value="0.8222670566925059"/>
              <add>
                <time/>
                <add>
                  <time/>
                  <add>
                    <pi/>
                    <const value="0.9051325054108186"/>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <add>
            <cos>
              <adf/>
            </cos>
            <add>
              <cos>
                <add>
                  <mul>
                    <cos>
                      <const value="0.6243693716398335"/>
                    </cos>
                    <pi/>
                  </mul>
                  <add>
                    <cos>
                      <const value="1.3209380037964829"/>
                    </cos>
                    <add>
                      <segment/>
                      <time/>
                    </add>
                  </add>
                </add>
              </cos>
              <sub>
                <const value="1.447360879033328"/>
                <cos>
                  <const value="1.3209380037964829"/>
                </cos>
              </sub>
            </add>
          </add>
          <mul>
            <pi/>
            <const value="1.8399068597408592"/>
          </mul>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="81.08491396836119" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <const value="0.8222670566925059"/>
              <add>
                <time/>
                <add>
                  <time/>
                  <add>
                    <pi/>
                    <const value="0.9051325054108186"/>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <cos>
            <cos>
              <sub>
                <div>
                  <const value="1.4159596372639005"/>
                  <const value="1.0013684946431638"/>
                </div>
                <cos>
                  <const value="1.3209380037964829"/>
                </cos>
              </sub>
            </cos>
          </cos>
          <sub>
            <const value="1.447360879033328"/>
            <cos>
              <const value="1.3209380037964829"/>
            </cos>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
</population>
