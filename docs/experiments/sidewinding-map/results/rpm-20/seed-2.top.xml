<population size="6">
  <genotype version="1" fitness="317.14311566406917" gait="rolling">
    <horizontal>
      <mul>
        <cos>
          <sub>
            <sub>
              <sub>
                <sub>
                  <segment/>
                  <time/>
                </sub>
                <sub>
                  <const value="0.7652923508130591"/>
                  <pi/>
                </sub>
              </sub>
              <time/>
            </sub>
            <sub>
              <time/>
              <pi/>
            </sub>
          </sub>
        </cos>
        <mul>
          <sin>
            <add>
              <add>
                <div>
                  <time/>
                  <const value="0.7078065803302411"/>
                </div>
                <div>
                  <add>
                    <const value="0.5955444934309697"/>
                    <time/>
                  </add>
                  <const value="0.7078065803302411"/>
                </div>
              </add>
              <add>
                <add>
                  <div>
                    <time/>
                    <const value="0.7078065803302411"/>
                  </div>
                  <div>
                    <time/>
                    <const value="0.7078065803302411"/>
                  </div>
                </add>
                <add>
                  <add>
                    <div>
                      <time/>
                      <const value="0.7078065803302411"/>
                    </div>
                    <div>
                      <time/>
                      <const value="0.7078065803302411"/>
                    </div>
                  </add>
                  <add>
                    <div>
                      <time/>
                      <const value="0.7078065803302411"/>
                    </div>
                    <div>
                      <time/>
                      <const value="0.7078065803302411"/>
                    </div>
                  </add>
                </add>
              </add>
            </add>
          </sin>
          <sin>
            <div>
              <const value="0.20527271689529014"/>
              <const value="0.8327109488159687"/>
            </div>
          </sin>
        </mul>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <add>
          <pi/>
          <const value="1.0531290813773904"/>
        </add>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="315.26943632086267" gait="rolling">
    <horizontal>
      <mul>
        <cos>
          <sub>
            <sub>
              <sub>
                <sub>
                  <segment/>
                  <time/>
                </sub>
                <sub>
                  <const value="0.7652923508130591"/>
                  <pi/>
                </sub>
              </sub>
              <sub>
                <time/>
                <pi/>
              </sub>
            </sub>
            <time/>
          </sub>
        </cos>
        <mul>
          <sin>
            <add>
              <add>
                <div>
                  <time/>
                  <const value="0.7078065803302411"/>
                </div>
                <div>
                  <add>
                    <const value="0.5955444934309697"/>
                    <time/>
                  </add>
                  <const value="0.7078065803302411"/>
                </div>
              </add>
              <add>
                <add>
                  <div>
                    <time/>
                    <const value="0.7078065803302411"/>
                  </div>
                  <div>
                    <add>
                      <const value="0.5955444934309697"/>
                      <time/>
                    </add>
                    <const value="0.7078065803302411"/>
                  </div>
                </add>
                <add>
                  <add>
                    <div>
                      <time/>
                      <const value="0.7078065803302411"/>
                    </div>
                    <div>
                      <time/>
                      <const value="0.7078065803302411"/>
                    </div>
                  </add>
                  <add>
                    <add>
                      <div>
                        <const value="0.20527271689529014"/>
                        <sin>
                          <pi/>
                        </sin>
                      </div>
                      <div>
                        <time/>
                        <const value="0.7078065803302411"/>
                      </div>
                    </add>
                    <add>
                      <div>
                        <const value="0.20527271689529014"/>
                        <const value="0.8327109488159687"/>
                      </div>
                      <div>
                        <time/>
                        <const value="0.7078065803302411"/>
                      </div>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </sin>
          <sin>
            <div>
              <const value="0.20527271689529014"/>
              <const value="0.8327109488159687"/>
            </div>
          </sin>
        </mul>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <pi/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="310.9441204524562" gait="rolling">
    <horizontal>
      <mul>
        <cos>
          <sub>
            <sub>
              <sub>
                <sub>
                  <segment/>
                  <time/>
                </sub>
                <sub>
                  <const value="0.7652923508130591"/>
                  <pi/>
                </sub>
              </sub>
              <time/>
            </sub>
            <sub>
              <time/>
              <pi/>
            </sub>
          </sub>
        </cos>
        <mul>
          <sin>
            <add>
              <add>
                <div>
                  <time/>
                  <const value="0.7078065803302411"/>
                </div>
                <div>
                  <add>
                    <const value="0.5955444934309697"/>
                    <time/>
                  </add>
                  <const value="0.7078065803302411"/>
                </div>
              </add>
              <add>
                <add>
                  <div>
                    <add>
                      <const value="0.5955444934309697"/>
                      <time/>
                    </add>
                    <const value="0.7078065803302411"/>
                  </div>
                  <div>
                    <time/>
                    <const value="0.7078065803302411"/>
                  </div>
                </add>
                <add>
                  <add>
                    <div>
                      <time/>
                      <const value="0.7078065803302411"/>
                    </div>
                    <div>
                      <time/>
                      <const value="0.7078065803302411"/>
                    </div>
                  </add>
                  <add>
                    <div>
                      <time/>
                      <const value="0.7078065803302411"/>
                    </div>
                    <div>
                      <time/>
                      <const value="0.7078065803302411"/>
                    </div>
                  </add>
                </add>
              </add>
            </add>
          </sin>
          <sin>
            <div>
              <const value="0.20527271689529014"/>
              <const value="0.8327109488159687"/>
            </div>
          </sin>
        </mul>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <add>
          <pi/>
          <adf/>
        </add>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="304.9710820090815" gait="rolling">
    <horizontal>
      <mul>
        <cos>
          <sub>
            <sub>
              <sub>
                <sub>
                  <segment/>
                  <time/>
                </sub>
                <sub>
                  <const value="0.7652923508130591"/>
                  <pi/>
                </sub>
              </sub>
              <sub>
                <time/>
                <pi/>
              </sub>
            </sub>
            <time/>
          </sub>
        </cos>
        <mul>
          <sin>
            <add>
              <add>
                <div>
                  <time/>
                  <const value="0.7078065803302411"/>
                </div>
                <div>
                  <add>
                    <const value="0.5955444934309697"/>
                    <time/>
                  </add>
                  <const value="0.7078065803302411"/>
                </div>
              </add>
              <add>
                <add>
                  <div>
                    <time/>
                    <const value="0.7078065803302411"/>
                  </div>
                  <div>
                    <add>
                      <const value="0.5955444934309697"/>
                      <time/>
                    </add>
                    <const value="0.7078065803302411"/>
                  </div>
                </add>
                <add>
                  <add>
                    <div>
                      <time/>
                      <const value="0.7078065803302411"/>
                    </div>
                    <div>
                      <time/>
                      <const value="0.7078065803302411"/>
                    </div>
                  </add>
                  <add>
                    <add>
                      <div>
                        <const value="0.20527271689529014"/>
                        <const value="0.8327109488159687"/>
                      </div>
                      <div>
                        <time/>
                        <const value="0.7078065803302411"/>
                      </div>
                    </add>
                    <add>
                      <div>
                        <const value="0.20527271689529014"/>
                        <const value="0.8327109488159687"/>
                      </div>
                      <div>
                        <time/>
                        <const value="0.7078065803302411"/>
                      </div>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </sin>
          <sin>
            <div>
              <const value="0.20527271689529014"/>
              <const value="0.8327109488159687"/>
            </div>
          </sin>
        </mul>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <pi/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="304.87414083979644" gait="rolling">
    <horizontal>
      <mul>
        <cos>
          <sub>
            <sub>
              <sub>
                <sub>
                  <segment/>
                  <time/>
                </sub>
                <sub>
                  <const value="0.7652923508130591"/>
                  <pi/>
                </sub>
              </sub>
              <sub>
                <time/>
                <pi/>
              </sub>
            </sub>
            <time/>
          </sub>
        </cos>
        <mul>
          <sin>
            <add>
              <add>
                <div>
                  <time/>
                  <const value="0.7078065803302411"/>
                </div>
                <div>
                  <add>
                    <const value="0.5955444934309697"/>
                    <time/>
                  </add>
                  <const value="0.7078065803302411"/>
                </div>
              </add>
              <add>
                <add>
                  <div>
                    <time/>
                    <const value="0.7078065803302411"/>
                  </div>
                  <div>
                    <add>
                      <const value="0.5955444934309697"/>
                      <time/>
                    </add>
                    <const value="0.7078065803302411"/>
                  </div>
                </add>
                <add>
                  <add>
                    <div>
                      <time/>
                      <const value="0.7078065803302411"/>
                    </div>
                    <div>
                      <time/>
                      <const value="0.7078065803302411"/>
                    </div>
                  </add>
                  <add>
                    <add>
                      <div>
                        <const value="0.20527271689529014"/>
                        <const value="0.8327109488159687"/>
                      </div>
                      <div>
                        <time/>
                        <const value="0.7078065803302411"/>
                      </div>
                    </add>
                    <add>
                      <div>
                        <const value="0.20527271689529014"/>
                        <const value="0.8327109488159687"/>
                      </div>
                      <div>
                        <time/>
                        <const value="0.7078065803302411"/>
                      </div>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </sin>
          <sin>
            <div>
              <const value="0.20527271689529014"/>
              <const value="0.8327109488159687"/>
            </div>
          </sin>
        </mul>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <sin>
          <add>
            <pi/>
            <adf/>
          </add>
        </sin>
        <pi/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="304.42488068073686" gait="rolling">
    <horizontal>
      <mul>
        <cos>
          <sub>
            <sub>
              <sub>
                <sub>
                  <segment/>
                  <time/>
                </sub>
                <sub>
                  <const value="0.7652923508130591"/>
                  <pi/>
                </sub>
              </sub>
              <time/>
            </sub>
            <sub>
              <time/>
              <pi/>
            </sub>
          </sub>
        </cos>
        <mul>
          <sin>
            <add>
              <add>
                <div>
                  <time/>
                  <const value="0.7078065803302411"/>
                </div>
                <div>
                  <add>
                    <const value="0.5955444934309697"/>
                    <time/>
                  </add>
                  <const value="0.7078065803302411"/>
                </div>
              </add>
              <add>
                <add>
                  <div>
                    <add>
                      <const value="0.5955444934309697"/>
                      <time/>
                    </add>
                    <const value="0.7078065803302411"/>
                  </div>
                  <div>
                    <time/>
                    <const value="0.7078065803302411"/>
                  </div>
                </add>
                <add>
                  <add>
                    <div>
                      <time/>
                      <const value="0.7078065803302411"/>
                    </div>
                    <div>
                      <time/>
                      <const value="0.7078065803302411"/>
                    </div>
                  </add>
                  <add>
                    <div>
                      <time/>
                      <const value="0.7078065803302411"/>
                    </div>
                    <div>
                      <time/>
                      <const value="0.7078065803302411"/>
                    </div>
                  </add>
                </add>
              </add>
            </add>
          </sin>
          <sin>
            <div>
              <const value="0.20527271689529014"/>
              <const value="0.8327109488159687"/>
            </div>
          </sin>
        </mul>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <pi/>
      </mul>
    </vertical>
  </genotype>
</population>
