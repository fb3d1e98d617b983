<population size="6">
  <genotype version="1" fitness="198.05152280307857" gait="tumbling">
    <horizontal>
      <div>
        <mul>
          <sub>
            <const value="1.3270821036037859"/>
            <const value="0.7892212557481282"/>
          </sub>
          <sin>
            <const value="1.886172825602031"/>
          </sin>
        </mul>
        <sin>
          <add>
            <const value="1.85885470611306"/>
            <pi/>
          </add>
        </sin>
      </div>
    </horizontal>
    <vertical>
      <cos>
        <sub>
          <sub>
            <mul>
              <sin>
                <adf/>
              </sin>
              <sub>
                <const value="1.2052120848650285"/>
                <sub>
                  <const value="0.7979114718158062"/>
                  <sub>
                    <time/>
                    <segment/>
                  </sub>
                </sub>
              </sub>
            </mul>
            <mul>
              <const value="1.3963191294075599"/>
              <time/>
            </mul>
          </sub>
          <sin>
            <mul>
              <sin>
                <sub>
                  <const value="0.05348564757258245"/>
                  <pi/>
                </sub>
              </sin>
              <sub>
                <sub>
                  <sub>
                    <sub>
                      <mul>
                        <sin>
                          <adf/>
                        </sin>
                        <sub>
                          <const value="0.05348564757258245"/>
                          <pi/>
                        </sub>
                      </mul>
                      <mul>
                        <const value="1.3963191294075599"/>
                        <time/>
                      </mul>
                    </sub>
                    <sin>
                      <cos>
                        <segment/>
                      </cos>
                    </sin>
                  </sub>
                  <sin>
                    <mul>
                      <const value="1.3963191294075599"/>
                      <time/>
                    </mul>
                  </sin>
                </sub>
                <sin>
                  <mul>
                    <sin>
                      <mul>
                        <const value="1.3963191294075599"/>
                        <time/>
                      </mul>
                    </sin>
                    <sub>
                      <mul>
                        <sin>
                          <adf/>
                        </sin>
                        <sub>
                          <const value="1.2052120848650285"/>
                          <segment/>
                        </sub>
                      </mul>
                      <mul>
                        <sin>
                          <adf/>
                        </sin>
                        <sub>
                          <sub>
                            <mul>
                              <const value="1.3963191294075599"/>
                              <time/>
                            </mul>
                            <mul>
                              <sin>
                                <pi/>
                              </sin>
                              <sub>
                                <sub>
                                  <mul>
                                    <const value="1.3963191294075599"/>
                                    <time/>
                                  </mul>
                                  <mul>
                                    <adf/>
                                    <segment/>
                                  </mul>
                                </sub>
                                <sin>
                                  <adf/>
                                </sin>
                              </sub>
                            </mul>
                          </sub>
                          <sin>
                            <adf/>
                          </sin>
                        </sub>
                      </mul>
                    </sub>
                  </mul>
                </sin>
              </sub>
            </mul>
          </sin>
        </sub>
      </cos>
    </vertical>
  </genotype>
  <genotype version="1" fitness="196.4899560272335" gait="tumbling">
    <horizontal>
      <div>
        <mul>
          <sub>
            <const value="1.3270821036037859"/>
            <const value="0.7892212557481282"/>
          </sub>
          <sin>
            <const value="1.886172825602031"/>
          </sin>
        </mul>
        <sin>
          <add>
            <const value="1.85885470611306"/>
            <pi/>
          </add>
        </sin>
      </div>
    </horizontal>
    <vertical>
      <cos>
        <sub>
          <sub>
            <mul>
              <sin>
                <adf/>
              </sin>
              <sub>
                <const value="1.2052120848650285"/>
                <sub>
                  <const value="0.7979114718158062"/>
                  <sub>
                    <time/>
                    <segment/>
                  </sub>
                </sub>
              </sub>
            </mul>
            <mul>
              <const value="1.3963191294075599"/>
              <time/>
            </mul>
          </sub>
          <sin>
            <mul>
              <sin>
                <sub>
                  <const value="0.05348564757258245"/>
                  <pi/>
                </sub>
              </sin>
              <sub>
                <sub>
                  <sub>
                    <sub>
                      <mul>
                        <sin>
                          <adf/>
                        </sin>
                        <sub>
                          <const value="0.05348564757258245"/>
                          <pi/>
                        </sub>
                      </mul>
                      <mul>
                        <const value="1.3963191294075599"/>
                        <time/>
                      </mul>
                    </sub>
                    <sin>
                      <cos>
                        <segment/>
                      </cos>
                    </sin>
                  </sub>
                  <sin>
                    <mul>
                      <const value="1.3963191294075599"/>
                      <time/>
                    </mul>
                  </sin>
                </sub>
                <sin>
                  <mul>
                    <sin>
                      <mul>
                        <const value="1.3963191294075599"/>
                        <time/>
                      </mul>
                    </sin>
                    <sub>
                      <mul>
                        <sin>
                          <adf/>
                        </sin>
                        <sub>
                          <const value="1.2052120848650285"/>
                          <segment/>
                        </sub>
                      </mul>
                      <mul>
                        <sin>
                          <adf/>
                        </sin>
                        <sub>
                          <const value="1.2052120848650285"/>
                          <segment/>
                        </sub>
                      </mul>
                    </sub>
                  </mul>
                </sin>
              </sub>
            </mul>
          </sin>
        </sub>
      </cos>
    </vertical>
  </genotype>
  <genotype version="1" fitness="196.4899560272335" gait="tumbling">
    <horizontal>
      <div>
        <mul>
          <sub>
            <const value="1.3270821036037859"/>
            <const value="0.7892212557481282"/>
          </sub>
          <sin>
            <const value="1.886172825602031"/>
          </sin>
        </mul>
        <sin>
          <add>
            <const value="1.85885470611306"/>
            <pi/>
          </add>
        </sin>
      </div>
    </horizontal>
    <vertical>
      <cos>
        <sub>
          <sub>
            <mul>
              <sin>
                <adf/>
              </sin>
              <sub>
                <const value="1.2052120848650285"/>
                <sub>
                  <const value="0.7979114718158062"/>
                  <sub>
                    <time/>
                    <segment/>
                  </sub>
                </sub>
              </sub>
            </mul>
            <mul>
              <const value="1.3963191294075599"/>
              <time/>
            </mul>
          </sub>
          <sin>
            <mul>
              <sin>
                <sub>
                  <const value="0.05348564757258245"/>
                  <pi/>
                </sub>
              </sin>
              <sub>
                <sub>
                  <sub>
                    <sub>
                      <mul>
                        <sin>
                          <adf/>
                        </sin>
                        <sub>
                          <const value="0.05348564757258245"/>
                          <pi/>
                        </sub>
                      </mul>
                      <mul>
                        <const value="1.3963191294075599"/>
                        <time/>
                      </mul>
                    </sub>
                    <sin>
                      <cos>
                        <segment/>
                      </cos>
                    </sin>
                  </sub>
                  <sin>
                    <mul>
                      <const value="1.3963191294075599"/>
                      <time/>
                    </mul>
                  </sin>
                </sub>
                <sin>
                  <mul>
                    <sin>
                      <adf/>
                    </sin>
                    <sub>
                      <mul>
                        <sin>
                          <adf/>
                        </sin>
                        <sub>
                          <const value="1.2052120848650285"/>
                          <segment/>
                        </sub>
                      </mul>
                      <mul>
                        <sin>
                          <adf/>
                        </sin>
                        <sub>
                          <const value="1.2052120848650285"/>
                          <segment/>
                        </sub>
                      </mul>
                    </sub>
                  </mul>
                </sin>
              </sub>
            </mul>
          </sin>
        </sub>
      </cos>
    </vertical>
  </genotype>
  <genotype version="1" fitness="195.2196616326889" gait="tumbling">
    <horizontal>
      <div>
        <mul>
          <sub>
            <const value="1.3270821036037859"/>
            <const value="0.7892212557481282"/>
          </sub>
          <sin>
            <const value="1.886172825602031"/>
          </sin>
        </mul>
        <sin>
          <add>
            <const value="1.85885470611306"/>
            <pi/>
          </add>
        </sin>
      </div>
    </horizontal>
    <vertical>
      <cos>
        <sub>
          <sub>
            <mul>
              <sin>
                <adf/>
              </sin>
              <sub>
                <const value="1.2052120848650285"/>
                <sub>
                  <const value="0.7979114718158062"/>
                  <sub>
                    <time/>
                    <segment/>
                  </sub>
                </sub>
              </sub>
            </mul>
            <mul>
              <const value="1.3963191294075599"/>
              <time/>
            </mul>
          </sub>
          <sin>
            <mul>
              <sin>
                <sub>
                  <const value="0.05348564757258245"/>
                  <pi/>
                </sub>
              </sin>
              <sub>
                <sub>
                  <sub>
                    <sub>
                      <mul>
                        <sin>
                          <mul>
                            <sin>
                              <sub>
                                <const value="0.05348564757258245"/>
                                <pi/>
                              </sub>
                            </sin>
                            <sub>
                              <sub>
                                <mul>
                                  <sin>
                                    <adf/>
                                  </sin>
                                  <sub>
                                    <const value="1.2052120848650285"/>
                                    <segment/>
                                  </sub>
                                </mul>
                                <mul>
                                  <const value="1.3963191294075599"/>
                                  <time/>
                                </mul>
                              </sub>
                              <sin>
                                <adf/>
                              </sin>
                            </sub>
                          </mul>
                        </sin>
                        <sub>
                          <const value="1.2052120848650285"/>
                          <mul>
                            <cos>
                              <segment/>
                            </cos>
                            <add>
                              <const value="1.0595158776881677"/>
                              <sin>
                                <const value="0.2346211100161033"/>
                              </sin>
                            </add>
                          </mul>
                        </sub>
                      </mul>
                      <mul>
                        <const value="1.3963191294075599"/>
                        <time/>
                      </mul>
                    </sub>
                    <sin>
                      <adf/>
                    </sin>
                  </sub>
                  <sin>
                    <mul>
                      <const value="1.3963191294075599"/>
                      <time/>
                    </mul>
                  </sin>
                </sub>
                <sin>
                  <mul>
                    <sin>
                      <mul>
                        <sin>
                          <sub>
                            <const value="0.05348564757258245"/>
                            <pi/>
                          </sub>
                        </sin>
                        <sub>
                          <sub>
                            <mul>
                              <const value="1.3963191294075599"/>
                              <time/>
                            </mul>
                            <mul>
                              <sin>
                                <sub>
                                  <const value="0.05348564757258245"/>
                                  <pi/>
                                </sub>
                              </sin>
                              <sub>
                                <sub>
                                  <sub>
                                    <mul>
                                      <const value="1.3963191294075599"/>
                                      <time/>
                                    </mul>
                                    <mul>
                                      <const value="1.3963191294075599"/>
                                      <time/>
                                    </mul>
                                  </sub>
                                  <sin>
                                    <sub>
                                      <const value="0.05348564757258245"/>
                                      <pi/>
                                    </sub>
                                  </sin>
                                </sub>
                                <adf/>
                              </sub>
                            </mul>
                          </sub>
                          <sin>
                            <adf/>
                          </sin>
                        </sub>
                      </mul>
                    </sin>
                    <sub>
                      <mul>
                        <sin>
                          <adf/>
                        </sin>
                        <sub>
                          <const value="1.2052120848650285"/>
                          <segment/>
                        </sub>
                      </mul>
                      <mul>
                        <sin>
                          <sub>
                            <const value="0.05348564757258245"/>
                            <pi/>
                          </sub>
                        </sin>
                        <sub>
                          <const value="1.2052120848650285"/>
                          <sin>
                            <pi/>
                          </sin>
                        </sub>
                      </mul>
                    </sub>
                  </mul>
                </sin>
              </sub>
            </mul>
          </sin>
        </sub>
      </cos>
    </vertical>
  </genotype>
  <genotype version="1" fitness="195.05937436598663" gait="tumbling">
    <horizontal>
      <div>
        <mul>
          <sub>
            <const value="1.3270821036037859"/>
            <const value="0.7892212557481282"/>
          </sub>
          <sin>
            <const value="1.886172825602031"/>
          </sin>
        </mul>
        <sin>
          <add>
            <const value="1.85885470611306"/>
            <pi/>
          </add>
        </sin>
      </div>
    </horizontal>
    <vertical>
      <cos>
        <sub>
          <sub>
            <mul>
              <sin>
                <adf/>
              </sin>
              <sub>
                <const value="1.2052120848650285"/>
                <sub>
                  <const value="0.7979114718158062"/>
                  <sub>
                    <time/>
                    <segment/>
                  </sub>
                </sub>
              </sub>
            </mul>
            <mul>
              <const value="1.3963191294075599"/>
              <time/>
            </mul>
          </sub>
          <sin>
            <mul>
              <sin>
                <sub>
                  <const value="0.05348564757258245"/>
                  <pi/>
                </sub>
              </sin>
              <sub>
                <sub>
                  <sub>
                    <sub>
                      <mul>
                        <sin>
                          <mul>
                            <sin>
                              <sub>
                                <const value="0.05348564757258245"/>
                                <pi/>
                              </sub>
                            </sin>
                            <sub>
                              <sub>
                                <mul>
                                  <sin>
                                    <adf/>
                                  </sin>
                                  <sub>
                                    <const value="1.2052120848650285"/>
                                    <segment/>
                                  </sub>
                                </mul>
                                <mul>
                                  <const value="1.3963191294075599"/>
                                  <time/>
                                </mul>
                              </sub>
                              <sin>
                                <adf/>
                              </sin>
                            </sub>
                          </mul>
                        </sin>
                        <sub>
                          <const value="1.2052120848650285"/>
                          <segment/>
                        </sub>
                      </mul>
                      <mul>
                        <const value="1.3963191294075599"/>
                        <time/>
                      </mul>
                    </sub>
                    <sin>
                      <adf/>
                    </sin>
                  </sub>
                  <sin>
                    <mul>
                      <const value="1.3963191294075599"/>
                      <time/>
                    </mul>
                  </sin>
                </sub>
                <sin>
                  <mul>
                    <sin>
                      <mul>
                        <sin>
                          <sub>
                            <const value="0.05348564757258245"/>
                            <pi/>
                          </sub>
                        </sin>
                        <sub>
                          <sub>
                            <mul>
                              <const value="1.3963191294075599"/>
                              <time/>
                            </mul>
                            <mul>
                              <sin>
                                <sub>
                                  <const value="0.05348564757258245"/>
                                  <pi/>
                                </sub>
                              </sin>
                              <sub>
                                <sub>
                                  <sub>
                                    <mul>
                                      <const value="1.3963191294075599"/>
                                      <time/>
                                    </mul>
                                    <mul>
                                      <const value="1.3963191294075599"/>
                                      <time/>
                                    </mul>
                                  </sub>
                                  <sin>
                                    <sub>
                                      <const value="0.05348564757258245"/>
                                      <pi/>
                                    </sub>
                                  </sin>
                                </sub>
                                <adf/>
                              </sub>
                            </mul>
                          </sub>
                          <sin>
                            <adf/>
                          </sin>
                        </sub>
                      </mul>
                    </sin>
                    <sub>
                      <mul>
                        <sin>
                          <adf/>
                        </sin>
                        <sub>
                          <const value="1.2052120848650285"/>
                          <segment/>
                        </sub>
                      </mul>
                      <mul>
                        <sin>
                          <sub>
                            <const value="0.05348564757258245"/>
                            <pi/>
                          </sub>
                        </sin>
                        <sub>
                          <const value="1.2052120848650285"/>
                          <segment/>
                        </sub>
                      </mul>
                    </sub>
                  </mul>
                </sin>
              </sub>
            </mul>
          </sin>
        </sub>
      </cos>
    </vertical>
  </genotype>
  <genotype version="1" fitness="194.94829768591333" gait="tumbling">
    <horizontal>
      <div>
        <mul>
          <mul>
            <sub>
              <const value="1.3270821036037859"/>
              <const value="0.7892212557481282"/>
            </sub>
            <sin>
              <const value="1.85885470611306"/>
            </sin>
          </mul>
          <cos>
            <sin>
              <const value="0.327867641684372"/>
            </sin>
          </cos>
        </mul>
        <sin>
          <add>
            <const value="1.886172825602031"/>
            <pi/>
          </add>
        </sin>
      </div>
    </horizontal>
    <vertical>
      <cos>
        <sub>
          <sub>
            <mul>
              <sin>
                <adf/>
              </sin>
              <sub>
                <const value="1.2052120848650285"/>
                <sub>
                  <const value="0.7979114718158062"/>
                  <sub>
                    <time/>
                    <segment/>
                  </sub>
                </sub>
              </sub>
            </mul>
            <mul>
              <const value="1.3963191294075599"/>
              <time/>
            </mul>
          </sub>
          <sin>
            <mul>
              <sin>
                <sub>
                  <const value="0.05348564757258245"/>
                  <pi/>
                </sub>
              </sin>
              <sub>
                <sub>
                  <mul>
                    <sin>
                      <adf/>
                    </sin>
                    <sub>
                      <time/>
                      <segment/>
                    </sub>
                  </mul>
                  <mul>
                    <const value="1.3963191294075599"/>
                    <time/>
                  </mul>
                </sub>
                <sin>
                  <mul>
                    <sin>
                      <mul>
                        <sin>
                          <sub>
                            <const value="0.05348564757258245"/>
                            <pi/>
                          </sub>
                        </sin>
                        <sub>
                          <sub>
                            <mul>
                              <const value="1.3963191294075599"/>
                              <time/>
                            </mul>
                            <mul>
                              <adf/>
                              <segment/>
                            </mul>
                          </sub>
                          <sin>
                            <adf/>
                          </sin>
                        </sub>
                      </mul>
                    </sin>
                    <sub>
                      <mul>
                        <sin>
                          <adf/>
                        </sin>
                        <sub>
                          <const value="1.2052120848650285"/>
                          <segment/>
                        </sub>
                      </mul>
                      <mul>
                        <sin>
                          <sub>
                            <const value="0.05348564757258245"/>
                            <pi/>
                          </sub>
                        </sin>
                        <segment/>
                      </mul>
                    </sub>
                  </mul>
                </sin>
              </sub>
            </mul>
          </sin>
        </sub>
      </cos>
    </vertical>
  </genotype>
</population>
