<population size="6">
  <genotype version="1" fitness="242.84450930824514" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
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
              <const value="0.7427194345546417"/>
              <segment/>
            </mul>
          </sub>
          <div>
            <cos>
              <sub>
                <sub>
                  <pi/>
                  <time/>
                </sub>
                <div>
                  <time/>
                  <cos>
                    <const value="1.3532737594188071"/>
                  </cos>
                </div>
              </sub>
            </cos>
            <pi/>
          </div>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <sin>
          <mul>
            <adf/>
            <const value="0.7727211075953195"/>
          </mul>
        </sin>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="241.4817419642527" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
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
              <const value="0.7427194345546417"/>
              <segment/>
            </mul>
          </sub>
          <const value="0.5761830715610756"/>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <mul>
          <adf/>
          <const value="0.7727211075953195"/>
        </mul>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="241.0388029655128" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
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
              <const value="0.7427194345546417"/>
              <segment/>
            </mul>
          </sub>
          <div>
            <cos>
              <mul>
                <sub>
                  <add>
                    <sin>
                      <const value="1.3532737594188071"/>
                    </sin>
                    <pi/>
                  </add>
                  <mul>
                    <sin>
                      <mul>
                        <const value="0.0463416754760686"/>
                        <time/>
                      </mul>
                    </sin>
                    <segment/>
                  </mul>
                </sub>
                <cos>
                  <const value="1.3532737594188071"/>
                </cos>
              </mul>
            </cos>
            <pi/>
          </div>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <sin>
          <mul>
            <adf/>
            <const value="0.7727211075953195"/>
          </mul>
        </sin>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="240.73686462233937" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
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
              <const value="0.7427194345546417"/>
              <segment/>
            </mul>
          </sub>
          <div>
            <cos>
              <mul>
                <sub>
                  <add>
                    <sin>
                      <const value="1.3532737594188071"/>
                    </sin>
                    <pi/>
                  </add>
                  <mul>
                    <const value="0.7427194345546417"/>
                    <segment/>
                  </mul>
                </sub>
                <cos>
                  <const value="1.3532737594188071"/>
                </cos>
              </mul>
            </cos>
            <pi/>
          </div>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <sin>
          <mul>
            <adf/>
            <const value="0.7727211075953195"/>
          </mul>
        </sin>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="240.47936523962133" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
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
                    <sub>
                      <add>
                        <segment/>
                        <pi/>
                      </add>
                      <segment/>
                    </sub>
                    <div>
                      <time/>
                      <const value="0.7427194345546417"/>
                    </div>
                  </sub>
                </cos>
                <pi/>
              </div>
            </add>
            <mul>
              <const value="0.7427194345546417"/>
              <segment/>
            </mul>
          </sub>
          <pi/>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <mul>
          <adf/>
          <const value="0.7727211075953195"/>
        </mul>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="234.8317972968874" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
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
                    <sub>
                      <add>
                        <segment/>
                        <pi/>
                      </add>
                      <segment/>
                    </sub>
                    <div>
                      <time/>
                      <const value="1.271994687468961"/>
                    </div>
                  </sub>
                </cos>
                <pi/>
              </div>
            </add>
            <mul>
              <const value="0.7427194345546417"/>
              <segment/>
            </mul>
          </sub>
          <pi/>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <sin>
          <mul>
            <adf/>
            <const value="0.7727211075953195"/>
          </mul>
        </sin>
      </sin>
    </vertical>
  </genotype>
</population>
