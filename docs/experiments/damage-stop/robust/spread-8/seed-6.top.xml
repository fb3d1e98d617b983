<population size="6">
  <genotype version="1" fitness="99.40824574128725" gait="rolling">
    <horizontal>
      <cos>
        <sub>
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
              <cos>
                <const value="1.3532737594188071"/>
              </cos>
              <pi/>
            </div>
          </add>
          <mul>
            <const value="1.3532737594188071"/>
            <const value="0.28470312052972946"/>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <const value="0.5865597836000342"/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="89.79995809078459" gait="rolling">
    <horizontal>
      <cos>
        <sub>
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
            <sin>
              <mul>
                <add>
                  <pi/>
                  <pi/>
                </add>
                <const value="0.975980801063832"/>
              </mul>
            </sin>
          </add>
          <mul>
            <const value="1.3532737594188071"/>
            <const value="0.28470312052972946"/>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <const value="0.5865597836000342"/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="88.17812390630475" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <sub>
                <add>
                  <mul>
                    <pi/>
                    <time/>
                  </mul>
                  <mul>
                    <const value="0.5852426829227912"/>
                    <pi/>
                  </mul>
                </add>
                <mul>
                  <pi/>
                  <const value="0.11643924536126882"/>
                </mul>
              </sub>
              <div>
                <cos>
                  <sub>
                    <add>
                      <mul>
                        <pi/>
                        <time/>
                      </mul>
                      <mul>
                        <pi/>
                        <time/>
                      </mul>
                    </add>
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
                  </sub>
                </cos>
                <mul>
                  <add>
                    <const value="1.3533900935090244"/>
                    <segment/>
                  </add>
                  <const value="1.2354780344049126"/>
                </mul>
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
  <genotype version="1" fitness="85.33060577455066" gait="rolling">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <cos>
              <pi/>
            </cos>
            <mul>
              <const value="1.784836690498264"/>
              <const value="0.28470312052972946"/>
            </mul>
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
        <const value="0.5865597836000342"/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="69.62942575888941" gait="rolling">
    <horizontal>
      <cos>
        <sub>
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
              <cos>
                <sub>
                  <sin>
                    <segment/>
                  </sin>
                  <pi/>
                </sub>
              </cos>
              <pi/>
            </div>
          </add>
          <mul>
            <const value="1.3532737594188071"/>
            <const value="0.28470312052972946"/>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <const value="0.5865597836000342"/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="68.56074308294069" gait="rolling">
    <horizontal>
      <cos>
        <sub>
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
              <cos>
                <const value="1.3532737594188071"/>
              </cos>
              <pi/>
            </div>
          </add>
          <mul>
            <const value="1.3532737594188071"/>
            <const value="0.5852426829227912"/>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <const value="0.5865597836000342"/>
      </mul>
    </vertical>
  </genotype>
</population>
