<population size="6">
  <genotype version="1" fitness="283.18359847063584">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <div>
              <time/>
              <const value="1.0676202893700495"/>
            </div>
            <pi/>
          </mul>
          <sub>
            <mul>
              <time/>
              <const value="0.6277958985870196"/>
            </mul>
            <sub>
              <mul>
                <div>
                  <segment/>
                  <const value="1.9905209758586142"/>
                </div>
                <pi/>
              </mul>
              <sub>
                <segment/>
                <mul>
                  <div>
                    <time/>
                    <const value="1.0676202893700495"/>
                  </div>
                  <pi/>
                </mul>
              </sub>
            </sub>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <sub>
          <adf/>
          <segment/>
        </sub>
        <div>
          <sub>
            <adf/>
            <pi/>
          </sub>
          <adf/>
        </div>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="265.4818571295219">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <cos>
              <sin>
                <const value="0.4371137518872903"/>
              </sin>
            </cos>
            <div>
              <mul>
                <const value="0.6277958985870196"/>
                <const value="1.689596269017343"/>
              </mul>
              <pi/>
            </div>
          </mul>
          <sub>
            <mul>
              <div>
                <time/>
                <const value="1.0676202893700495"/>
              </div>
              <pi/>
            </mul>
            <sub>
              <mul>
                <time/>
                <const value="1.768899347376587"/>
              </mul>
              <sub>
                <mul>
                  <div>
                    <segment/>
                    <const value="1.9905209758586142"/>
                  </div>
                  <pi/>
                </mul>
                <sub>
                  <pi/>
                  <add>
                    <const value="1.8174980685724829"/>
                    <sub>
                      <mul>
                        <const value="0.7240470055755197"/>
                        <cos>
                          <time/>
                        </cos>
                      </mul>
                      <sub>
                        <add>
                          <sub>
                            <const value="1.9556348768537195"/>
                            <sub>
                              <mul>
                                <time/>
                                <const value="1.8791916927144139"/>
                              </mul>
                              <sub>
                                <segment/>
                                <time/>
                              </sub>
                            </sub>
                          </sub>
                          <div>
                            <time/>
                            <pi/>
                          </div>
                        </add>
                        <div>
                          <time/>
                          <const value="1.0676202893700495"/>
                        </div>
                      </sub>
                    </sub>
                  </add>
                </sub>
              </sub>
            </sub>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <sub>
          <adf/>
          <segment/>
        </sub>
        <div>
          <time/>
          <adf/>
        </div>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="264.7826246866916">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <cos>
              <sin>
                <const value="0.4371137518872903"/>
              </sin>
            </cos>
            <div>
              <mul>
                <const value="0.6277958985870196"/>
                <const value="1.689596269017343"/>
              </mul>
              <pi/>
            </div>
          </mul>
          <sub>
            <mul>
              <div>
                <time/>
                <const value="1.0676202893700495"/>
              </div>
              <pi/>
            </mul>
            <sub>
              <mul>
                <time/>
                <const value="1.768899347376587"/>
              </mul>
              <sub>
                <mul>
                  <div>
                    <segment/>
                    <const value="1.9905209758586142"/>
                  </div>
                  <pi/>
                </mul>
                <sub>
                  <pi/>
                  <add>
                    <const value="1.8174980685724829"/>
                    <sub>
                      <mul>
                        <const value="0.7240470055755197"/>
                        <cos>
                          <time/>
                        </cos>
                      </mul>
                      <sub>
                        <add>
                          <sub>
                            <const value="1.9556348768537195"/>
                            <sub>
                              <mul>
                                <time/>
                                <const value="1.8791916927144139"/>
                              </mul>
                              <sub>
                                <segment/>
                                <time/>
                              </sub>
                            </sub>
                          </sub>
                          <div>
                            <time/>
                            <pi/>
                          </div>
                        </add>
                        <div>
                          <time/>
                          <const value="1.0676202893700495"/>
                        </div>
                      </sub>
                    </sub>
                  </add>
                </sub>
              </sub>
            </sub>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <sub>
          <adf/>
          <segment/>
        </sub>
        <div>
          <add>
            <segment/>
            <time/>
          </add>
          <adf/>
        </div>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="263.65477288657263">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <cos>
              <sin>
                <const value="0.4371137518872903"/>
              </sin>
            </cos>
            <div>
              <mul>
                <const value="0.6277958985870196"/>
                <const value="1.689596269017343"/>
              </mul>
              <pi/>
            </div>
          </mul>
          <sub>
            <mul>
              <div>
                <time/>
                <const value="1.0676202893700495"/>
              </div>
              <pi/>
            </mul>
            <sub>
              <mul>
                <time/>
                <const value="1.768899347376587"/>
              </mul>
              <sub>
                <mul>
                  <div>
                    <time/>
                    <const value="1.0676202893700495"/>
                  </div>
                  <pi/>
                </mul>
                <sub>
                  <sub>
                    <segment/>
                    <sub>
                      <mul>
                        <div>
                          <segment/>
                          <const value="1.9905209758586142"/>
                        </div>
                        <pi/>
                      </mul>
                      <const value="0.5319803732088024"/>
                    </sub>
                  </sub>
                  <sin>
                    <add>
                      <const value="1.9556348768537195"/>
                      <cos>
                        <const value="1.7005569208448161"/>
                      </cos>
                    </add>
                  </sin>
                </sub>
              </sub>
            </sub>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <sub>
          <adf/>
          <pi/>
        </sub>
        <div>
          <div>
            <segment/>
            <pi/>
          </div>
          <adf/>
        </div>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="259.67331333480706">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <cos>
              <sin>
                <add>
                  <const value="1.9556348768537195"/>
                  <cos>
                    <const value="1.7005569208448161"/>
                  </cos>
                </add>
              </sin>
            </cos>
            <div>
              <mul>
                <pi/>
                <segment/>
              </mul>
              <pi/>
            </div>
          </mul>
          <sub>
            <sub>
              <const value="0.2303460571770506"/>
              <sub>
                <mul>
                  <div>
                    <time/>
                    <const value="0.7189415020725627"/>
                  </div>
                  <pi/>
                </mul>
                <sub>
                  <segment/>
                  <sub>
                    <segment/>
                    <div>
                      <pi/>
                      <const value="0.8327109488159687"/>
                    </div>
                  </sub>
                </sub>
              </sub>
            </sub>
            <sin>
              <add>
                <time/>
                <cos>
                  <const value="1.7005569208448161"/>
                </cos>
              </add>
            </sin>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <pi/>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="259.0514594847278">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <cos>
              <sin>
                <const value="0.4371137518872903"/>
              </sin>
            </cos>
            <div>
              <mul>
                <const value="0.6277958985870196"/>
                <const value="1.689596269017343"/>
              </mul>
              <pi/>
            </div>
          </mul>
          <sub>
            <mul>
              <div>
                <time/>
                <const value="1.0676202893700495"/>
              </div>
              <pi/>
            </mul>
            <sub>
              <mul>
                <time/>
                <const value="1.768899347376587"/>
              </mul>
              <sub>
                <mul>
                  <div>
                    <segment/>
                    <const value="1.9905209758586142"/>
                  </div>
                  <pi/>
                </mul>
                <sub>
                  <segment/>
                  <sub>
                    <mul>
                      <div>
                        <time/>
                        <const value="1.0676202893700495"/>
                      </div>
                      <pi/>
                    </mul>
                    <const value="1.0852945538925762"/>
                  </sub>
                </sub>
              </sub>
            </sub>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <sub>
          <adf/>
          <pi/>
        </sub>
        <div>
          <div>
            <segment/>
            <pi/>
          </div>
          <adf/>
        </div>
      </mul>
    </vertical>
  </genotype>
</population>
