<population size="6">
  <genotype version="1" fitness="290.5640749693702">
    <horizontal>
      <cos>
        <add>
          <time/>
          <sub>
            <add>
              <time/>
              <sub>
                <add>
                  <time/>
                  <sub>
                    <add>
                      <time/>
                      <sub>
                        <add>
                          <time/>
                          <sub>
                            <add>
                              <time/>
                              <sub>
                                <add>
                                  <time/>
                                  <mul>
                                    <segment/>
                                    <const value="0.795047422120015"/>
                                  </mul>
                                </add>
                                <const value="0.6196869915024783"/>
                              </sub>
                            </add>
                            <const value="0.6196869915024783"/>
                          </sub>
                        </add>
                        <const value="0.6196869915024783"/>
                      </sub>
                    </add>
                    <const value="0.6196869915024783"/>
                  </sub>
                </add>
                <const value="0.6196869915024783"/>
              </sub>
            </add>
            <const value="0.6196869915024783"/>
          </sub>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <add>
        <const value="1.7906884145747621"/>
        <add>
          <div>
            <pi/>
            <adf/>
          </div>
          <cos>
            <cos>
              <mul>
                <const value="0.6131528213810633"/>
                <adf/>
              </mul>
            </cos>
          </cos>
        </add>
      </add>
    </vertical>
  </genotype>
  <genotype version="1" fitness="278.4278086512208">
    <horizontal>
      <cos>
        <add>
          <time/>
          <sub>
            <add>
              <time/>
              <sub>
                <add>
                  <time/>
                  <sub>
                    <add>
                      <time/>
                      <sub>
                        <add>
                          <time/>
                          <sub>
                            <add>
                              <time/>
                              <sub>
                                <add>
                                  <time/>
                                  <mul>
                                    <segment/>
                                    <const value="0.795047422120015"/>
                                  </mul>
                                </add>
                                <const value="0.6196869915024783"/>
                              </sub>
                            </add>
                            <const value="0.6196869915024783"/>
                          </sub>
                        </add>
                        <const value="0.6196869915024783"/>
                      </sub>
                    </add>
                    <const value="0.6196869915024783"/>
                  </sub>
                </add>
                <const value="0.1076553671430982"/>
              </sub>
            </add>
            <const value="0.6196869915024783"/>
          </sub>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <add>
        <div>
          <const value="1.9198708806774796"/>
          <adf/>
        </div>
        <cos>
          <mul>
            <const value="0.24782786289688552"/>
            <div>
              <mul>
                <add>
                  <div>
                    <pi/>
                    <adf/>
                  </div>
                  <sub>
                    <time/>
                    <pi/>
                  </sub>
                </add>
                <div>
                  <time/>
                  <adf/>
                </div>
              </mul>
              <div>
                <div>
                  <segment/>
                  <adf/>
                </div>
                <div>
                  <pi/>
                  <adf/>
                </div>
              </div>
            </div>
          </mul>
        </cos>
      </add>
    </vertical>
  </genotype>
  <genotype version="1" fitness="278.4278086512208">
    <horizontal>
      <cos>
        <add>
          <time/>
          <sub>
            <add>
              <time/>
              <sub>
                <add>
                  <time/>
                  <sub>
                    <add>
                      <time/>
                      <sub>
                        <add>
                          <time/>
                          <sub>
                            <add>
                              <time/>
                              <sub>
                                <add>
                                  <time/>
                                  <mul>
                                    <segment/>
                                    <const value="0.795047422120015"/>
                                  </mul>
                                </add>
                                <const value="0.6196869915024783"/>
                              </sub>
                            </add>
                            <const value="0.6196869915024783"/>
                          </sub>
                        </add>
                        <const value="0.6196869915024783"/>
                      </sub>
                    </add>
                    <const value="0.6196869915024783"/>
                  </sub>
                </add>
                <const value="0.1076553671430982"/>
              </sub>
            </add>
            <const value="0.6196869915024783"/>
          </sub>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <add>
        <div>
          <const value="1.9198708806774796"/>
          <adf/>
        </div>
        <cos>
          <mul>
            <const value="0.24782786289688552"/>
            <div>
              <mul>
                <add>
                  <div>
                    <const value="0.4725851239115326"/>
                    <const value="0.12735833720411005"/>
                  </div>
                  <sub>
                    <time/>
                    <pi/>
                  </sub>
                </add>
                <div>
                  <div>
                    <const value="1.9198708806774796"/>
                    <adf/>
                  </div>
                  <div>
                    <const value="1.9198708806774796"/>
                    <adf/>
                  </div>
                </div>
              </mul>
              <div>
                <div>
                  <segment/>
                  <adf/>
                </div>
                <div>
                  <pi/>
                  <adf/>
                </div>
              </div>
            </div>
          </mul>
        </cos>
      </add>
    </vertical>
  </genotype>
  <genotype version="1" fitness="277.2130359086251">
    <horizontal>
      <cos>
        <add>
          <time/>
          <sub>
            <add>
              <time/>
              <sub>
                <add>
                  <time/>
                  <sub>
                    <add>
                      <time/>
                      <sub>
                        <add>
                          <time/>
                          <sub>
                            <add>
                              <time/>
                              <sub>
                                <add>
                                  <time/>
                                  <mul>
                                    <segment/>
                                    <const value="0.795047422120015"/>
                                  </mul>
                                </add>
                                <const value="0.6196869915024783"/>
                              </sub>
                            </add>
                            <const value="0.6196869915024783"/>
                          </sub>
                        </add>
                        <const value="0.6196869915024783"/>
                      </sub>
                    </add>
                    <const value="0.6196869915024783"/>
                  </sub>
                </add>
                <const value="0.6196869915024783"/>
              </sub>
            </add>
            <const value="0.6196869915024783"/>
          </sub>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <add>
        <sub>
          <cos>
            <adf/>
          </cos>
          <cos>
            <adf/>
          </cos>
        </sub>
        <add>
          <div>
            <pi/>
            <adf/>
          </div>
          <cos>
            <cos>
              <mul>
                <const value="0.6131528213810633"/>
                <adf/>
              </mul>
            </cos>
          </cos>
        </add>
      </add>
    </vertical>
  </genotype>
  <genotype version="1" fitness="277.2130359086251">
    <horizontal>
      <cos>
        <add>
          <time/>
          <sub>
            <add>
              <time/>
              <sub>
                <add>
                  <time/>
                  <sub>
                    <add>
                      <time/>
                      <sub>
                        <add>
                          <time/>
                          <sub>
                            <add>
                              <time/>
                              <sub>
                                <add>
                                  <time/>
                                  <mul>
                                    <segment/>
                                    <const value="0.795047422120015"/>
                                  </mul>
                                </add>
                                <const value="0.6196869915024783"/>
                              </sub>
                            </add>
                            <const value="0.6196869915024783"/>
                          </sub>
                        </add>
                        <const value="0.6196869915024783"/>
                      </sub>
                    </add>
                    <const value="0.6196869915024783"/>
                  </sub>
                </add>
                <const value="0.6196869915024783"/>
              </sub>
            </add>
            <const value="0.6196869915024783"/>
          </sub>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <add>
        <sub>
          <cos>
            <adf/>
          </cos>
          <pi/>
        </sub>
        <add>
          <div>
            <pi/>
            <adf/>
          </div>
          <cos>
            <cos>
              <mul>
                <const value="0.6131528213810633"/>
                <adf/>
              </mul>
            </cos>
          </cos>
        </add>
      </add>
    </vertical>
  </genotype>
  <genotype version="1" fitness="277.2130359086251">
    <horizontal>
      <cos>
        <add>
          <time/>
          <sub>
            <add>
              <time/>
              <sub>
                <add>
                  <time/>
                  <sub>
                    <add>
                      <time/>
                      <sub>
                        <add>
                          <time/>
                          <sub>
                            <add>
                              <time/>
                              <sub>
                                <add>
                                  <time/>
                                  <mul>
                                    <segment/>
                                    <const value="0.795047422120015"/>
                                  </mul>
                                </add>
                                <const value="0.6196869915024783"/>
                              </sub>
                            </add>
                            <const value="0.6196869915024783"/>
                          </sub>
                        </add>
                        <const value="0.6196869915024783"/>
                      </sub>
                    </add>
                    <const value="0.6196869915024783"/>
                  </sub>
                </add>
                <const value="0.6196869915024783"/>
              </sub>
            </add>
            <const value="0.6196869915024783"/>
          </sub>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <add>
        <sub>
          <cos>
            <adf/>
          </cos>
          <const value="0.8763073649935544"/>
        </sub>
        <add>
          <div>
            <pi/>
            <adf/>
          </div>
          <cos>
            <cos>
              <mul>
                <add>
                  <div>
                    <segment/>
                    <const value="0.6590319528364876"/>
                  </div>
                  <sub>
                    <adf/>
                    <sub>
                      <pi/>
                      <pi/>
                    </sub>
                  </sub>
                </add>
                <div>
                  <div>
                    <add>
                      <sub>
                        <adf/>
                        <pi/>
                      </sub>
                      <sub>
                        <const value="0.4602259396358461"/>
                        <sin>
                          <adf/>
                        </sin>
                      </sub>
                    </add>
                    <add>
                      <adf/>
                      <pi/>
                    </add>
                  </div>
                  <div>
                    <add>
                      <segment/>
                      <sub>
                        <time/>
                        <pi/>
                      </sub>
                    </add>
                    <add>
                      <adf/>
                      <pi/>
                    </add>
                  </div>
                </div>
              </mul>
            </cos>
          </cos>
        </add>
      </add>
    </vertical>
  </genotype>
</population>
