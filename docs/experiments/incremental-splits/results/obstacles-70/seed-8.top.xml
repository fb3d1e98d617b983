<population size="6">
  <genotype version="1" fitness="295.3083311515995">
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
                <pi/>
              </cos>
            </sin>
            <sin>
              <const value="0.846300158050006"/>
            </sin>
          </add>
          <div>
            <const value="1.6495921749018392"/>
            <sin>
              <add>
                <const value="1.453349931464879"/>
                <const value="0.6430264602324474"/>
              </add>
            </sin>
          </div>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="289.7417495910885">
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
                <pi/>
              </cos>
            </sin>
            <sin>
              <cos>
                <const value="1.5394596986684592"/>
              </cos>
            </sin>
          </add>
          <div>
            <const value="1.6495921749018392"/>
            <sin>
              <add>
                <const value="1.453349931464879"/>
                <const value="0.6430264602324474"/>
              </add>
            </sin>
          </div>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="286.3829594119367">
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
                    <const value="1.5001258808383213"/>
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
              <const value="0.846300158050006"/>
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
  <genotype version="1" fitness="284.9846469985238">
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
                <time/>
              </cos>
            </sin>
            <sin>
              <div>
                <adf/>
                <const value="0.677572683515306"/>
              </div>
            </sin>
          </add>
          <div>
            <const value="1.8344153160008327"/>
            <sin>
              <const value="0.846300158050006"/>
            </sin>
          </div>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="284.0300428271724">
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
                <pi/>
              </cos>
            </sin>
            <sin>
              <mul>
                <adf/>
                <adf/>
              </mul>
            </sin>
          </add>
          <div>
            <const value="1.6495921749018392"/>
            <sin>
              <add>
                <const value="1.453349931464879"/>
                <const value="0.6430264602324474"/>
              </add>
            </sin>
          </div>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="282.7259529573203">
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
            <mul>
              <adf/>
              <const value="0.7829434879605945"/>
            </mul>
            <cos>
              <pi/>
            </cos>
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
</population>
