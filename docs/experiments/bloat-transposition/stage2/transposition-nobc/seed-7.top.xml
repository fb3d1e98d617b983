<population size="6">
  <genotype version="1" fitness="120.0">
    <horizontal>
      <sin>
        <add>
          <add>
            <add>
              <time/>
              <segment/>
            </add>
            <add>
              <mul>
                <time/>
                <pi/>
              </mul>
              <div>
                <segment/>
                <add>
                  <add>
                    <time/>
                    <segment/>
                  </add>
                  <add>
                    <mul>
                      <pi/>
                      <sin>
                        <div>
                          <sub>
                            <const value="1.282681767916708"/>
                            <const value="0.9788368932883822"/>
                          </sub>
                          <lrf/>
                        </div>
                      </sin>
                    </mul>
                    <div>
                      <pi/>
                      <time/>
                    </div>
                  </add>
                </add>
              </div>
            </add>
          </add>
          <add>
            <mul>
              <time/>
              <pi/>
            </mul>
            <div>
              <pi/>
              <const value="1.2349853181169226"/>
            </div>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <pi/>
        <div>
          <time/>
          <adf/>
        </div>
      </mul>
    </vertical>
    <sensor orientation="-1.3993775970895677" range="0.4390803071562054" threshold="0.6225552155455781"/>
  </genotype>
  <genotype version="1" fitness="117.16337188606765">
    <horizontal>
      <sin>
        <add>
          <add>
            <add>
              <time/>
              <segment/>
            </add>
            <add>
              <mul>
                <time/>
                <pi/>
              </mul>
              <div>
                <segment/>
                <add>
                  <add>
                    <time/>
                    <segment/>
                  </add>
                  <add>
                    <mul>
                      <pi/>
                      <sin>
                        <div>
                          <sub>
                            <const value="1.282681767916708"/>
                            <const value="0.9788368932883822"/>
                          </sub>
                          <sub>
                            <const value="1.282681767916708"/>
                            <const value="0.9788368932883822"/>
                          </sub>
                        </div>
                      </sin>
                    </mul>
                    <div>
                      <pi/>
                      <time/>
                    </div>
                  </add>
                </add>
              </div>
            </add>
          </add>
          <add>
            <mul>
              <time/>
              <pi/>
            </mul>
            <const value="1.9652610130245456"/>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <pi/>
        <div>
          <time/>
          <adf/>
        </div>
      </mul>
    </vertical>
    <sensor orientation="1.2189406742684619" range="0.6757616109566956" threshold="0.31262034661733845"/>
  </genotype>
  <genotype version="1" fitness="117.16337188606765">
    <horizontal>
      <sin>
        <add>
          <add>
            <add>
              <time/>
              <segment/>
            </add>
            <add>
              <mul>
                <time/>
                <pi/>
              </mul>
              <div>
                <segment/>
                <add>
                  <add>
                    <time/>
                    <segment/>
                  </add>
                  <add>
                    <mul>
                      <pi/>
                      <sin>
                        <div>
                          <sub>
                            <const value="1.282681767916708"/>
                            <const value="0.9788368932883822"/>
                          </sub>
                          <sub>
                            <const value="1.282681767916708"/>
                            <const value="0.9788368932883822"/>
                          </sub>
                        </div>
                      </sin>
                    </mul>
                    <div>
                      <pi/>
                      <time/>
                    </div>
                  </add>
                </add>
              </div>
            </add>
          </add>
          <add>
            <mul>
              <time/>
              <pi/>
            </mul>
            <const value="1.9652610130245456"/>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <pi/>
        <div>
          <time/>
          <adf/>
        </div>
      </mul>
    </vertical>
    <sensor orientation="1.2189406742684619" range="0.6757616109566956" threshold="0.5457635453550348"/>
  </genotype>
  <genotype version="1" fitness="117.16337188606765">
    <horizontal>
      <sin>
        <add>
          <add>
            <add>
              <time/>
              <segment/>
            </add>
            <add>
              <mul>
                <time/>
                <pi/>
              </mul>
              <div>
                <segment/>
                <add>
                  <add>
                    <time/>
                    <segment/>
                  </add>
                  <add>
                    <mul>
                      <pi/>
                      <sin>
                        <div>
                          <sub>
                            <const value="1.282681767916708"/>
                            <const value="0.9788368932883822"/>
                          </sub>
                          <sub>
                            <const value="1.282681767916708"/>
                            <const value="0.9788368932883822"/>
                          </sub>
                        </div>
                      </sin>
                    </mul>
                    <div>
                      <pi/>
                      <time/>
                    </div>
                  </add>
                </add>
              </div>
            </add>
          </add>
          <add>
            <mul>
              <time/>
              <pi/>
            </mul>
            <const value="1.9652610130245456"/>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <pi/>
        <div>
          <time/>
          <adf/>
        </div>
      </mul>
    </vertical>
    <sensor orientation="0.7219387102471919" range="0.6757616109566956" threshold="0.5457635453550348"/>
  </genotype>
  <genotype version="1" fitness="117.16337188606765">
    <horizontal>
      <sin>
        <add>
          <add>
            <add>
              <time/>
              <segment/>
            </add>
            <add>
              <mul>
                <time/>
                <pi/>
              </mul>
              <div>
                <segment/>
                <add>
                  <add>
                    <time/>
                    <segment/>
                  </add>
                  <add>
                    <mul>
                      <pi/>
                      <sin>
                        <div>
                          <sub>
                            <const value="1.282681767916708"/>
                            <const value="0.9788368932883822"/>
                          </sub>
                          <sub>
                            <const value="1.282681767916708"/>
                            <const value="0.9788368932883822"/>
                          </sub>
                        </div>
                      </sin>
                    </mul>
                    <div>
                      <pi/>
                      <time/>
                    </div>
                  </add>
                </add>
              </div>
            </add>
          </add>
          <add>
            <mul>
              <time/>
              <pi/>
            </mul>
            <const value="1.9652610130245456"/>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <pi/>
        <div>
          <time/>
          <adf/>
        </div>
      </mul>
    </vertical>
    <sensor orientation="1.2189406742684619" range="0.6757616109566956" threshold="0.34707887124318626"/>
  </genotype>
  <genotype version="1" fitness="117.16337188606765">
    <horizontal>
      <sin>
        <add>
          <add>
            <add>
              <time/>
              <segment/>
            </add>
            <add>
              <mul>
                <time/>
                <pi/>
              </mul>
              <div>
                <segment/>
                <add>
                  <add>
                    <time/>
                    <segment/>
                  </add>
                  <add>
                    <mul>
                      <pi/>
                      <sin>
                        <div>
                          <sub>
                            <const value="1.282681767916708"/>
                            <const value="0.9788368932883822"/>
                          </sub>
                          <sub>
                            <const value="1.282681767916708"/>
                            <const value="0.9788368932883822"/>
                          </sub>
                        </div>
                      </sin>
                    </mul>
                    <div>
                      <pi/>
                      <time/>
                    </div>
                  </add>
                </add>
              </div>
            </add>
          </add>
          <add>
            <mul>
              <time/>
              <pi/>
            </mul>
            <const value="1.9652610130245456"/>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <pi/>
        <div>
          <time/>
          <adf/>
        </div>
      </mul>
    </vertical>
    <sensor orientation="1.2189406742684619" range="0.6757616109566956" threshold="0.19291414076839433"/>
  </genotype>
</population>
