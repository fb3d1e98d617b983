<population size="6">
  <genotype version="1" fitness="293.5910925841916">
    <horizontal>
      <cos>
        <add>
          <cos>
            <sin>
              <add>
                <sub>
                  <const value="1.1259113114124863"/>
                  <segment/>
                </sub>
                <sub>
                  <const value="0.9323096673515565"/>
                  <div>
                    <div>
                      <sub>
                        <time/>
                        <segment/>
                      </sub>
                      <pi/>
                    </div>
                    <mul>
                      <mul>
                        <const value="0.37973143753383365"/>
                        <time/>
                      </mul>
                      <add>
                        <time/>
                        <div>
                          <sub>
                            <time/>
                            <segment/>
                          </sub>
                          <pi/>
                        </div>
                      </add>
                    </mul>
                  </div>
                </sub>
              </add>
            </sin>
          </cos>
          <sub>
            <pi/>
            <sub>
              <mul>
                <mul>
                  <const value="0.21280900696760674"/>
                  <time/>
                </mul>
                <add>
                  <time/>
                  <pi/>
                </add>
              </mul>
              <add>
                <sub>
                  <const value="1.1259113114124863"/>
                  <segment/>
                </sub>
                <sub>
                  <const value="0.9323096673515565"/>
                  <div>
                    <div>
                      <sub>
                        <time/>
                        <segment/>
                      </sub>
                      <pi/>
                    </div>
                    <mul>
                      <sin>
                        <const value="0.42963137803130924"/>
                      </sin>
                      <sub>
                        <pi/>
                        <const value="1.1538788630075913"/>
                      </sub>
                    </mul>
                  </div>
                </sub>
              </add>
            </sub>
          </sub>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <cos>
          <div>
            <add>
              <const value="0.4474599980076406"/>
              <pi/>
            </add>
            <const value="1.2308503164083586"/>
          </div>
        </cos>
        <adf/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="292.85456343986067">
    <horizontal>
      <cos>
        <add>
          <cos>
            <sin>
              <add>
                <sub>
                  <const value="1.1259113114124863"/>
                  <segment/>
                </sub>
                <sub>
                  <const value="0.9323096673515565"/>
                  <div>
                    <div>
                      <sub>
                        <time/>
                        <segment/>
                      </sub>
                      <pi/>
                    </div>
                    <mul>
                      <mul>
                        <const value="0.37973143753383365"/>
                        <time/>
                      </mul>
                      <add>
                        <time/>
                        <div>
                          <sub>
                            <time/>
                            <segment/>
                          </sub>
                          <pi/>
                        </div>
                      </add>
                    </mul>
                  </div>
                </sub>
              </add>
            </sin>
          </cos>
          <sub>
            <pi/>
            <sub>
              <mul>
                <mul>
                  <const value="0.21280900696760674"/>
                  <time/>
                </mul>
                <add>
                  <time/>
                  <pi/>
                </add>
              </mul>
              <add>
                <sub>
                  <const value="1.1259113114124863"/>
                  <segment/>
                </sub>
                <sub>
                  <const value="0.9323096673515565"/>
                  <div>
                    <div>
                      <sub>
                        <time/>
                        <segment/>
                      </sub>
                      <pi/>
                    </div>
                    <mul>
                      <sin>
                        <const value="0.42963137803130924"/>
                      </sin>
                      <sub>
                        <pi/>
                        <const value="1.1538788630075913"/>
                      </sub>
                    </mul>
                  </div>
                </sub>
              </add>
            </sub>
          </sub>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <const value="1.2308503164083586"/>
        <adf/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="285.9241937010351">
    <horizontal>
      <cos>
        <add>
          <cos>
            <sin>
              <add>
                <sub>
                  <const value="1.1259113114124863"/>
                  <segment/>
                </sub>
                <sub>
                  <const value="0.9323096673515565"/>
                  <div>
                    <div>
                      <sub>
                        <time/>
                        <segment/>
                      </sub>
                      <pi/>
                    </div>
                    <mul>
                      <mul>
                        <const value="0.21280900696760674"/>
                        <time/>
                      </mul>
                      <add>
                        <time/>
                        <div>
                          <sub>
                            <const value="1.8491382491806372"/>
                            <segment/>
                          </sub>
                          <pi/>
                        </div>
                      </add>
                    </mul>
                  </div>
                </sub>
              </add>
            </sin>
          </cos>
          <sub>
            <pi/>
            <sub>
              <mul>
                <mul>
                  <const value="0.21280900696760674"/>
                  <time/>
                </mul>
                <add>
                  <time/>
                  <div>
                    <pi/>
                    <time/>
                  </div>
                </add>
              </mul>
              <add>
                <sub>
                  <const value="1.1259113114124863"/>
                  <segment/>
                </sub>
                <sub>
                  <const value="0.9323096673515565"/>
                  <div>
                    <div>
                      <sub>
                        <time/>
                        <segment/>
                      </sub>
                      <pi/>
                    </div>
                    <mul>
                      <sin>
                        <const value="0.42963137803130924"/>
                      </sin>
                      <sub>
                        <pi/>
                        <const value="1.1538788630075913"/>
                      </sub>
                    </mul>
                  </div>
                </sub>
              </add>
            </sub>
          </sub>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <cos>
          <div>
            <add>
              <const value="0.4474599980076406"/>
              <pi/>
            </add>
            <const value="1.2308503164083586"/>
          </div>
        </cos>
        <adf/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="283.2402560360651">
    <horizontal>
      <cos>
        <add>
          <cos>
            <sin>
              <add>
                <sub>
                  <const value="1.1259113114124863"/>
                  <segment/>
                </sub>
                <mul>
                  <pi/>
                  <const value="0.576521801571567"/>
                </mul>
              </add>
            </sin>
          </cos>
          <sub>
            <pi/>
            <sub>
              <mul>
                <mul>
                  <const value="0.21280900696760674"/>
                  <time/>
                </mul>
                <add>
                  <time/>
                  <div>
                    <pi/>
                    <time/>
                  </div>
                </add>
              </mul>
              <add>
                <sub>
                  <const value="1.1259113114124863"/>
                  <segment/>
                </sub>
                <sub>
                  <const value="0.9323096673515565"/>
                  <div>
                    <div>
                      <sub>
                        <time/>
                        <segment/>
                      </sub>
                      <pi/>
                    </div>
                    <mul>
                      <sin>
                        <const value="0.42963137803130924"/>
                      </sin>
                      <sub>
                        <pi/>
                        <const value="1.1538788630075913"/>
                      </sub>
                    </mul>
                  </div>
                </sub>
              </add>
            </sub>
          </sub>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="272.18387891513504">
    <horizontal>
      <cos>
        <add>
          <cos>
            <sin>
              <add>
                <sub>
                  <cos>
                    <cos>
                      <sub>
                        <const value="0.21280900696760674"/>
                        <segment/>
                      </sub>
                    </cos>
                  </cos>
                  <sub>
                    <cos>
                      <cos>
                        <sub>
                          <const value="1.8491382491806372"/>
                          <segment/>
                        </sub>
                      </cos>
                    </cos>
                    <sub>
                      <div>
                        <div>
                          <sub>
                            <const value="1.1259113114124863"/>
                            <segment/>
                          </sub>
                          <pi/>
                        </div>
                        <mul>
                          <const value="0.21280900696760674"/>
                          <time/>
                        </mul>
                      </div>
                      <pi/>
                    </sub>
                  </sub>
                </sub>
                <add>
                  <segment/>
                  <const value="1.4249112053796076"/>
                </add>
              </add>
            </sin>
          </cos>
          <sub>
            <mul>
              <mul>
                <const value="0.21280900696760674"/>
                <time/>
              </mul>
              <add>
                <time/>
                <pi/>
              </add>
            </mul>
            <add>
              <sub>
                <const value="1.1259113114124863"/>
                <segment/>
              </sub>
              <sub>
                <const value="0.9323096673515565"/>
                <div>
                  <div>
                    <sub>
                      <time/>
                      <segment/>
                    </sub>
                    <pi/>
                  </div>
                  <mul>
                    <sin>
                      <const value="0.42963137803130924"/>
                    </sin>
                    <sub>
                      <pi/>
                      <const value="1.1538788630075913"/>
                    </sub>
                  </mul>
                </div>
              </sub>
            </add>
          </sub>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <cos>
          <pi/>
        </cos>
        <adf/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="267.57980490024414">
    <horizontal>
      <cos>
        <add>
          <cos>
            <sin>
              <add>
                <sub>
                  <cos>
                    <cos>
                      <sub>
                        <const value="1.8491382491806372"/>
                        <segment/>
                      </sub>
                    </cos>
                  </cos>
                  <sub>
                    <div>
                      <segment/>
                      <const value="0.9323096673515565"/>
                    </div>
                    <pi/>
                  </sub>
                </sub>
                <add>
                  <segment/>
                  <const value="1.4249112053796076"/>
                </add>
              </add>
            </sin>
          </cos>
          <sub>
            <pi/>
            <sub>
              <mul>
                <mul>
                  <const value="0.21280900696760674"/>
                  <time/>
                </mul>
                <add>
                  <time/>
                  <div>
                    <pi/>
                    <time/>
                  </div>
                </add>
              </mul>
              <add>
                <sub>
                  <const value="1.1259113114124863"/>
                  <segment/>
                </sub>
                <sub>
                  <const value="0.9323096673515565"/>
                  <div>
                    <div>
                      <sub>
                        <time/>
                        <segment/>
                      </sub>
                      <pi/>
                    </div>
                    <mul>
                      <sin>
                        <const value="0.42963137803130924"/>
                      </sin>
                      <sub>
                        <pi/>
                        <const value="1.1538788630075913"/>
                      </sub>
                    </mul>
                  </div>
                </sub>
              </add>
            </sub>
          </sub>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <cos>
          <cos>
            <div>
              <mul>
                <time/>
                <adf/>
              </mul>
              <const value="1.1032180759398318"/>
            </div>
          </cos>
        </cos>
        <adf/>
      </mul>
    </vertical>
  </genotype>
</population>
