<population size="6">
  <genotype version="1" fitness="129.73318920845787" gait="rolling">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <cos>
              <sin>
                <add>
                  <add>
                    <cos>
                      <pi/>
                    </cos>
                    <mul>
                      <pi/>
                      <segment/>
                    </mul>
                  </add>
                  <mul>
                    <cos>
                      <const value="1.3532737594188071"/>
                    </cos>
                    <div>
                      <segment/>
                      <mul>
                        <const value="0.6776953472944138"/>
                        <pi/>
                      </mul>
                    </div>
                  </mul>
                </add>
              </sin>
            </cos>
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
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <const value="0.48364931778747966"/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="112.32649382762172" gait="rolling">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <cos>
              <sin>
                <div>
                  <const value="0.602708210865968"/>
                  <segment/>
                </div>
              </sin>
            </cos>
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
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <const value="0.48364931778747966"/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="109.51602269968032" gait="rolling">
    <horizontal>
      <cos>
        <sub>
          <sub>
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
              <mul>
                <pi/>
                <time/>
              </mul>
            </sub>
            <div>
              <time/>
              <cos>
                <const value="1.3532737594188071"/>
              </cos>
            </div>
          </sub>
          <div>
            <time/>
            <pi/>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <const value="0.48364931778747966"/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="106.80330504743218" gait="rolling">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <cos>
              <sin>
                <add>
                  <add>
                    <cos>
                      <sub>
                        <sub>
                          <segment/>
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
                    <mul>
                      <pi/>
                      <time/>
                    </mul>
                  </add>
                  <mul>
                    <cos>
                      <const value="1.3532737594188071"/>
                    </cos>
                    <div>
                      <time/>
                      <cos>
                        <sub>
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
                            <const value="0.641309117136067"/>
                          </sub>
                          <div>
                            <segment/>
                            <segment/>
                          </div>
                        </sub>
                      </cos>
                    </div>
                  </mul>
                </add>
              </sin>
            </cos>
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
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <const value="0.48364931778747966"/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="106.5995140281632" gait="rolling">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <cos>
              <sin>
                <add>
                  <add>
                    <cos>
                      <pi/>
                    </cos>
                    <mul>
                      <pi/>
                      <segment/>
                    </mul>
                  </add>
                  <mul>
                    <cos>
                      <const value="1.3532737594188071"/>
                    </cos>
                    <div>
                      <segment/>
                      <mul>
                        <const value="0.6776953472944138"/>
                        <pi/>
                      </mul>
                    </div>
                  </mul>
                </add>
              </sin>
            </cos>
            <div>
              <cos>
                <sin>
                  <const value="0.6845378242438498"/>
                </sin>
              </cos>
              <time/>
            </div>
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
        <const value="0.48364931778747966"/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="99.8592635107871" gait="rolling">
    <horizontal>
      <cos>
        <sub>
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
              <time/>
              <cos>
                <const value="1.3532737594188071"/>
              </cos>
            </div>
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
        <const value="0.48364931778747966"/>
      </mul>
    </vertical>
  </genotype>
</population>
