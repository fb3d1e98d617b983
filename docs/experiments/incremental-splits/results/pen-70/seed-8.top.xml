<population size="6">
  <genotype version="1" fitness="43.085811000007084">
    <horizontal>
      <cos>
        <mul>
          <div>
            <sub>
              <segment/>
              <time/>
            </sub>
            <sub>
              <div>
                <mul>
                  <time/>
                  <const value="1.293802777864831"/>
                </mul>
                <sin>
                  <pi/>
                </sin>
              </div>
              <cos>
                <pi/>
              </cos>
            </sub>
          </div>
          <add>
            <sin>
              <const value="0.3694196320832652"/>
            </sin>
            <sub>
              <sin>
                <pi/>
              </sin>
              <add>
                <sin>
                  <sub>
                    <const value="1.9417996332457164"/>
                    <const value="1.2907598328481473"/>
                  </sub>
                </sin>
                <sub>
                  <cos>
                    <pi/>
                  </cos>
                  <add>
                    <pi/>
                    <add>
                      <add>
                        <pi/>
                        <pi/>
                      </add>
                      <sin>
                        <sub>
                          <const value="1.9417996332457164"/>
                          <const value="1.2907598328481473"/>
                        </sub>
                      </sin>
                    </add>
                  </add>
                </sub>
              </add>
            </sub>
          </add>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <sub>
          <add>
            <sin>
              <add>
                <const value="1.4596396277796078"/>
                <pi/>
              </add>
            </sin>
            <sin>
              <sin>
                <cos>
                  <pi/>
                </cos>
              </sin>
            </sin>
          </add>
          <div>
            <const value="1.0801691996621365"/>
            <sin>
              <add>
                <adf/>
                <const value="1.8344153160008327"/>
              </add>
            </sin>
          </div>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="43.045342513536475">
    <horizontal>
      <cos>
        <mul>
          <div>
            <sub>
              <segment/>
              <time/>
            </sub>
            <sub>
              <div>
                <segment/>
                <segment/>
              </div>
              <cos>
                <pi/>
              </cos>
            </sub>
          </div>
          <add>
            <sin>
              <const value="0.3694196320832652"/>
            </sin>
            <sub>
              <sin>
                <pi/>
              </sin>
              <add>
                <sin>
                  <sub>
                    <const value="1.9417996332457164"/>
                    <const value="1.2907598328481473"/>
                  </sub>
                </sin>
                <sub>
                  <cos>
                    <pi/>
                  </cos>
                  <add>
                    <add>
                      <pi/>
                      <pi/>
                    </add>
                    <sin>
                      <sub>
                        <const value="1.9417996332457164"/>
                        <const value="1.2907598328481473"/>
                      </sub>
                    </sin>
                  </add>
                </sub>
              </add>
            </sub>
          </add>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <sub>
          <add>
            <sin>
              <cos>
                <add>
                  <div>
                    <time/>
                    <adf/>
                  </div>
                  <mul>
                    <div>
                      <const value="1.6495921749018392"/>
                      <sin>
                        <add>
                          <const value="1.453349931464879"/>
                          <const value="0.6430264602324474"/>
                        </add>
                      </sin>
                    </div>
                    <sub>
                      <cos>
                        <adf/>
                      </cos>
                      <mul>
                        <const value="1.8344153160008327"/>
                        <const value="0.3757793490579535"/>
                      </mul>
                    </sub>
                  </mul>
                </add>
              </cos>
            </sin>
            <sin>
              <cos>
                <pi/>
              </cos>
            </sin>
          </add>
          <div>
            <const value="1.0801691996621365"/>
            <sin>
              <add>
                <adf/>
                <const value="1.8344153160008327"/>
              </add>
            </sin>
          </div>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="42.73343200841777">
    <horizontal>
      <cos>
        <mul>
          <div>
            <sub>
              <segment/>
              <time/>
            </sub>
            <sub>
              <div>
                <segment/>
                <segment/>
              </div>
              <cos>
                <pi/>
              </cos>
            </sub>
          </div>
          <add>
            <sin>
              <sub>
                <const value="1.9417996332457164"/>
                <const value="1.2907598328481473"/>
              </sub>
            </sin>
            <sub>
              <cos>
                <pi/>
              </cos>
              <add>
                <pi/>
                <add>
                  <add>
                    <pi/>
                    <pi/>
                  </add>
                  <sin>
                    <sub>
                      <const value="1.9417996332457164"/>
                      <const value="1.2907598328481473"/>
                    </sub>
                  </sin>
                </add>
              </add>
            </sub>
          </add>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <sub>
          <add>
            <sin>
              <const value="1.796927588622343"/>
            </sin>
            <sin>
              <cos>
                <pi/>
              </cos>
            </sin>
          </add>
          <div>
            <const value="0.6430264602324474"/>
            <sin>
              <cos>
                <pi/>
              </cos>
            </sin>
          </div>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="42.73000168170111">
    <horizontal>
      <cos>
        <mul>
          <div>
            <sub>
              <segment/>
              <time/>
            </sub>
            <sub>
              <div>
                <segment/>
                <segment/>
              </div>
              <cos>
                <pi/>
              </cos>
            </sub>
          </div>
          <add>
            <sin>
              <const value="0.3694196320832652"/>
            </sin>
            <sub>
              <sin>
                <pi/>
              </sin>
              <add>
                <pi/>
                <add>
                  <add>
                    <pi/>
                    <pi/>
                  </add>
                  <sin>
                    <sub>
                      <const value="1.9417996332457164"/>
                      <const value="1.2907598328481473"/>
                    </sub>
                  </sin>
                </add>
              </add>
            </sub>
          </add>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <sub>
          <add>
            <sin>
              <cos>
                <pi/>
              </cos>
            </sin>
            <sin>
              <sin>
                <cos>
                  <add>
                    <div>
                      <time/>
                      <adf/>
                    </div>
                    <const value="1.9290002300417193"/>
                  </add>
                </cos>
              </sin>
            </sin>
          </add>
          <div>
            <const value="1.6495921749018392"/>
            <sin>
              <add>
                <adf/>
                <const value="1.8344153160008327"/>
              </add>
            </sin>
          </div>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="42.54539439842051">
    <horizontal>
      <cos>
        <mul>
          <div>
            <sub>
              <segment/>
              <time/>
            </sub>
            <sub>
              <div>
                <segment/>
                <segment/>
              </div>
              <cos>
                <pi/>
              </cos>
            </sub>
          </div>
          <add>
            <sin>
              <sub>
                <const value="1.9417996332457164"/>
                <const value="1.2907598328481473"/>
              </sub>
            </sin>
            <sub>
              <sin>
                <pi/>
              </sin>
              <add>
                <sin>
                  <sub>
                    <const value="1.9417996332457164"/>
                    <const value="1.2907598328481473"/>
                  </sub>
                </sin>
                <sub>
                  <cos>
                    <pi/>
                  </cos>
                  <add>
                    <pi/>
                    <add>
                      <add>
                        <pi/>
                        <pi/>
                      </add>
                      <sin>
                        <sub>
                          <const value="1.9417996332457164"/>
                          <const value="1.2907598328481473"/>
                        </sub>
                      </sin>
                    </add>
                  </add>
                </sub>
              </add>
            </sub>
          </add>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <sub>
          <add>
            <sin>
              <cos>
                <pi/>
              </cos>
            </sin>
            <sin>
              <cos>
                <pi/>
              </cos>
            </sin>
          </add>
          <div>
            <const value="1.6495921749018392"/>
            <sin>
              <add>
                <cos>
                  <pi/>
                </cos>
                <sub>
                  <add>
                    <const value="1.453349931464879"/>
                    <const value="0.6430264602324474"/>
                  </add>
                  <div>
                    <const value="1.6495921749018392"/>
                    <sin>
                      <sin>
                        <cos>
                          <pi/>
                        </cos>
                      </sin>
                    </sin>
                  </div>
                </sub>
              </add>
            </sin>
          </div>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="42.52457351692707">
    <horizontal>
      <cos>
        <mul>
          <div>
            <sub>
              <segment/>
              <time/>
            </sub>
            <sub>
              <div>
                <segment/>
                <segment/>
              </div>
              <cos>
                <pi/>
              </cos>
            </sub>
          </div>
          <add>
            <sin>
              <const value="0.3694196320832652"/>
            </sin>
            <sub>
              <sin>
                <pi/>
              </sin>
              <add>
                <sin>
                  <sub>
                    <const value="1.9417996332457164"/>
                    <const value="1.2907598328481473"/>
                  </sub>
                </sin>
                <sub>
                  <cos>
                    <pi/>
                  </cos>
                  <add>
                    <pi/>
                    <add>
                      <add>
                        <pi/>
                        <pi/>
                      </add>
                      <sin>
                        <sub>
                          <const value="1.9417996332457164"/>
                          <const value="1.2907598328481473"/>
                        </sub>
                      </sin>
                    </add>
                  </add>
                </sub>
              </add>
            </sub>
          </add>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <sub>
          <add>
            <sin>
              <cos>
                <div>
                  <const value="1.6495921749018392"/>
                  <sin>
                    <add>
                      <sin>
                        <cos>
                          <mul>
                            <time/>
                            <segment/>
                          </mul>
                        </cos>
                      </sin>
                      <sin>
                        <cos>
                          <pi/>
                        </cos>
                      </sin>
                    </add>
                  </sin>
                </div>
              </cos>
            </sin>
            <sin>
              <add>
                <adf/>
                <const value="1.8344153160008327"/>
              </add>
            </sin>
          </add>
          <div>
            <const value="1.0801691996621365"/>
            <sin>
              <add>
                <adf/>
                <const value="1.8344153160008327"/>
              </add>
            </sin>
          </div>
        </sub>
      </mul>
    </vertical>
  </genotype>
</population>
