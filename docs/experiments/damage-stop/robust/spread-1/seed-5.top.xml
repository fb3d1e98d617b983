<population size="6">
  <genotype version="1" fitness="202.7455855099016" gait="tumbling">
    <horizontal>
      <sub>
        <div>
          <add>
            <add>
              <sub>
                <const value="1.6829178524684838"/>
                <time/>
              </sub>
              <sub>
                <sub>
                  <mul>
                    <time/>
                    <pi/>
                  </mul>
                  <sub>
                    <mul>
                      <sub>
                        <time/>
                        <const value="1.917416762404819"/>
                      </sub>
                      <div>
                        <const value="1.543380911429368"/>
                        <pi/>
                      </div>
                    </mul>
                    <sub>
                      <div>
                        <segment/>
                        <const value="1.7306323622997986"/>
                      </div>
                      <add>
                        <mul>
                          <const value="1.9581104448851177"/>
                          <time/>
                        </mul>
                        <sub>
                          <time/>
                          <pi/>
                        </sub>
                      </add>
                    </sub>
                  </sub>
                </sub>
                <sin>
                  <const value="0.7149826480871526"/>
                </sin>
              </sub>
            </add>
            <mul>
              <div>
                <pi/>
                <const value="0.43007535306530875"/>
              </div>
              <time/>
            </mul>
          </add>
          <cos>
            <sub>
              <div>
                <add>
                  <sub>
                    <const value="1.7306323622997986"/>
                    <time/>
                  </sub>
                  <sub>
                    <pi/>
                    <segment/>
                  </sub>
                </add>
                <const value="1.7306323622997986"/>
              </div>
              <add>
                <mul>
                  <const value="1.9581104448851177"/>
                  <time/>
                </mul>
                <sub>
                  <time/>
                  <const value="1.8972155153142285"/>
                </sub>
              </add>
            </sub>
          </cos>
        </div>
        <cos>
          <sub>
            <div>
              <segment/>
              <const value="1.7306323622997986"/>
            </div>
            <add>
              <mul>
                <const value="1.9581104448851177"/>
                <time/>
              </mul>
              <sub>
                <time/>
                <pi/>
              </sub>
            </add>
          </sub>
        </cos>
      </sub>
    </horizontal>
    <vertical>
      <sub>
        <div>
          <time/>
          <div>
            <const value="0.7619269179472012"/>
            <div>
              <segment/>
              <time/>
            </div>
          </div>
        </div>
        <adf/>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="201.09963847835095" gait="tumbling">
    <horizontal>
      <sub>
        <div>
          <add>
            <add>
              <sub>
                <const value="1.6829178524684838"/>
                <time/>
              </sub>
              <sub>
                <sub>
                  <mul>
                    <time/>
                    <pi/>
                  </mul>
                  <sub>
                    <mul>
                      <sub>
                        <time/>
                        <const value="1.917416762404819"/>
                      </sub>
                      <div>
                        <const value="1.543380911429368"/>
                        <pi/>
                      </div>
                    </mul>
                    <sub>
                      <div>
                        <segment/>
                        <const value="1.7306323622997986"/>
                      </div>
                      <add>
                        <mul>
                          <const value="1.9581104448851177"/>
                          <time/>
                        </mul>
                        <sub>
                          <time/>
                          <pi/>
                        </sub>
                      </add>
                    </sub>
                  </sub>
                </sub>
                <sin>
                  <const value="0.7149826480871526"/>
                </sin>
              </sub>
            </add>
            <mul>
              <div>
                <pi/>
                <const value="0.43007535306530875"/>
              </div>
              <time/>
            </mul>
          </add>
          <cos>
            <sub>
              <div>
                <add>
                  <sub>
                    <const value="1.7306323622997986"/>
                    <time/>
                  </sub>
                  <sub>
                    <pi/>
                    <segment/>
                  </sub>
                </add>
                <const value="1.7306323622997986"/>
              </div>
              <add>
                <mul>
                  <const value="1.9581104448851177"/>
                  <time/>
                </mul>
                <sub>
                  <time/>
                  <const value="0.43007535306530875"/>
                </sub>
              </add>
            </sub>
          </cos>
        </div>
        <cos>
          <segment/>
        </cos>
      </sub>
    </horizontal>
    <vertical>
      <sub>
        <div>
          <add>
            <cos>
              <const value="0.5012203620113118"/>
            </cos>
            <const value="0.11371548866827363"/>
          </add>
          <sub>
            <time/>
            <adf/>
          </sub>
        </div>
        <mul>
          <adf/>
          <pi/>
        </mul>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="199.8200244350837" gait="tumbling">
    <horizontal>
      <sub>
        <div>
          <add>
            <add>
              <mul>
                <time/>
                <div>
                  <sub>
                    <const value="1.6829178524684838"/>
                    <time/>
                  </sub>
                  <add>
                    <const value="0.7357439428184529"/>
                    <time/>
                  </add>
                </div>
              </mul>
              <sub>
                <mul>
                  <sub>
                    <time/>
                    <const value="1.917416762404819"/>
                  </sub>
                  <div>
                    <cos>
                      <const value="1.3532737594188071"/>
                    </cos>
                    <pi/>
                  </div>
                </mul>
                <sub>
                  <div>
                    <segment/>
                    <const value="1.3353096873468608"/>
                  </div>
                  <pi/>
                </sub>
              </sub>
            </add>
            <mul>
              <div>
                <pi/>
                <const value="0.43007535306530875"/>
              </div>
              <add>
                <time/>
                <add>
                  <mul>
                    <time/>
                    <pi/>
                  </mul>
                  <sub>
                    <mul>
                      <div>
                        <pi/>
                        <const value="0.43007535306530875"/>
                      </div>
                      <add>
                        <time/>
                        <add>
                          <mul>
                            <time/>
                            <pi/>
                          </mul>
                          <sub>
                            <mul>
                              <sub>
                                <time/>
                                <const value="1.917416762404819"/>
                              </sub>
                              <div>
                                <cos>
                                  <const value="1.3532737594188071"/>
                                </cos>
                                <pi/>
                              </div>
                            </mul>
                            <sub>
                              <div>
                                <segment/>
                                <const value="1.4708436153728903"/>
                              </div>
                              <pi/>
                            </sub>
                          </sub>
                        </add>
                      </add>
                    </mul>
                    <sub>
                      <div>
                        <segment/>
                        <const value="1.4708436153728903"/>
                      </div>
                      <pi/>
                    </sub>
                  </sub>
                </add>
              </add>
            </mul>
          </add>
          <cos>
            <sub>
              <div>
                <segment/>
                <const value="1.7306323622997986"/>
              </div>
              <add>
                <mul>
                  <const value="1.9581104448851177"/>
                  <time/>
                </mul>
                <sub>
                  <time/>
                  <pi/>
                </sub>
              </add>
            </sub>
          </cos>
        </div>
        <cos>
          <cos>
            <time/>
          </cos>
        </cos>
      </sub>
    </horizontal>
    <vertical>
      <sub>
        <div>
          <add>
            <cos>
              <const value="0.5012203620113118"/>
            </cos>
            <const value="0.7619269179472012"/>
          </add>
          <sub>
            <const value="1.954964702785816"/>
            <adf/>
          </sub>
        </div>
        <mul>
          <adf/>
          <pi/>
        </mul>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="198.54112003498724" gait="tumbling">
    <horizontal>
      <sub>
        <div>
          <add>
            <add>
              <sub>
                <const value="1.6829178524684838"/>
                <time/>
              </sub>
              <sub>
                <sub>
                  <mul>
                    <time/>
                    <pi/>
                  </mul>
                  <sub>
                    <div>
                      <segment/>
                      <const value="1.3353096873468608"/>
                    </div>
                    <pi/>
                  </sub>
                </sub>
                <sin>
                  <const value="0.7149826480871526"/>
                </sin>
              </sub>
            </add>
            <mul>
              <div>
                <pi/>
                <const value="0.43007535306530875"/>
              </div>
              <time/>
            </mul>
          </add>
          <cos>
            <sub>
              <div>
                <add>
                  <sub>
                    <const value="1.7306323622997986"/>
                    <time/>
                  </sub>
                  <sub>
                    <pi/>
                    <segment/>
                  </sub>
                </add>
                <const value="1.7306323622997986"/>
              </div>
              <add>
                <mul>
                  <const value="1.9581104448851177"/>
                  <time/>
                </mul>
                <sub>
                  <time/>
                  <const value="1.8972155153142285"/>
                </sub>
              </add>
            </sub>
          </cos>
        </div>
        <cos>
          <segment/>
        </cos>
      </sub>
    </horizontal>
    <vertical>
      <sub>
        <const value="1.954964702785816"/>
        <adf/>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="197.4916021188195" gait="tumbling">
    <horizontal>
      <sub>
        <div>
          <add>
            <mul>
              <time/>
              <pi/>
            </mul>
            <sub>
              <mul>
                <time/>
                <pi/>
              </mul>
              <sub>
                <div>
                  <segment/>
                  <const value="1.3353096873468608"/>
                </div>
                <pi/>
              </sub>
            </sub>
          </add>
          <cos>
            <sub>
              <div>
                <segment/>
                <const value="1.7306323622997986"/>
              </div>
              <add>
                <mul>
                  <const value="1.9581104448851177"/>
                  <time/>
                </mul>
                <sub>
                  <time/>
                  <const value="1.8972155153142285"/>
                </sub>
              </add>
            </sub>
          </cos>
        </div>
        <cos>
          <segment/>
        </cos>
      </sub>
    </horizontal>
    <vertical>
      <sub>
        <time/>
        <adf/>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="196.19038890309093" gait="tumbling">
    <horizontal>
      <sub>
        <div>
          <add>
            <add>
              <sub>
                <time/>
                <const value="1.8972155153142285"/>
              </sub>
              <sub>
                <sub>
                  <div>
                    <time/>
                    <cos>
                      <const value="1.9581104448851177"/>
                    </cos>
                  </div>
                  <segment/>
                </sub>
                <sin>
                  <add>
                    <time/>
                    <add>
                      <time/>
                      <segment/>
                    </add>
                  </add>
                </sin>
              </sub>
            </add>
            <mul>
              <div>
                <time/>
                <const value="0.43007535306530875"/>
              </div>
              <add>
                <const value="0.6986665603419586"/>
                <time/>
              </add>
            </mul>
          </add>
          <cos>
            <sub>
              <div>
                <segment/>
                <const value="1.917416762404819"/>
              </div>
              <add>
                <mul>
                  <const value="1.9581104448851177"/>
                  <time/>
                </mul>
                <sub>
                  <time/>
                  <pi/>
                </sub>
              </add>
            </sub>
          </cos>
        </div>
        <cos>
          <cos>
            <time/>
          </cos>
        </cos>
      </sub>
    </horizontal>
    <vertical>
      <sub>
        <div>
          <add>
            <cos>
              <sin>
                <segment/>
              </sin>
            </cos>
            <const value="0.11371548866827363"/>
          </add>
          <sub>
            <time/>
            <adf/>
          </sub>
        </div>
        <mul>
          <adf/>
          <pi/>
        </mul>
      </sub>
    </vertical>
  </genotype>
</population>
