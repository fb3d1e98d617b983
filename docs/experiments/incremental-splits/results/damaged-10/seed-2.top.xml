<population size="6">
  <genotype version="1" fitness="255.73340081670574">
    <horizontal>
      <sin>
        <add>
          <mul>
            <cos>
              <sin>
                <cos>
                  <cos>
                    <const value="1.4831562827526594"/>
                  </cos>
                </cos>
              </sin>
            </cos>
            <sub>
              <sub>
                <mul>
                  <add>
                    <div>
                      <const value="0.12389767906443816"/>
                      <time/>
                    </div>
                    <sin>
                      <add>
                        <div>
                          <const value="0.12389767906443816"/>
                          <time/>
                        </div>
                        <pi/>
                      </add>
                    </sin>
                  </add>
                  <const value="1.0816099535911439"/>
                </mul>
                <sub>
                  <segment/>
                  <pi/>
                </sub>
              </sub>
              <cos>
                <pi/>
              </cos>
            </sub>
          </mul>
          <div>
            <cos>
              <mul>
                <cos>
                  <pi/>
                </cos>
                <mul>
                  <pi/>
                  <sin>
                    <div>
                      <const value="0.20527271689529014"/>
                      <const value="0.8327109488159687"/>
                    </div>
                  </sin>
                </mul>
              </mul>
            </cos>
            <sin>
              <add>
                <div>
                  <const value="0.12389767906443816"/>
                  <time/>
                </div>
                <pi/>
              </add>
            </sin>
          </div>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <time/>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="254.9076653399271">
    <horizontal>
      <sin>
        <add>
          <mul>
            <cos>
              <mul>
                <pi/>
                <sin>
                  <div>
                    <const value="0.20527271689529014"/>
                    <const value="0.8327109488159687"/>
                  </div>
                </sin>
              </mul>
            </cos>
            <sub>
              <sub>
                <mul>
                  <add>
                    <div>
                      <const value="0.12389767906443816"/>
                      <time/>
                    </div>
                    <sin>
                      <add>
                        <div>
                          <const value="0.12389767906443816"/>
                          <time/>
                        </div>
                        <pi/>
                      </add>
                    </sin>
                  </add>
                  <const value="1.0816099535911439"/>
                </mul>
                <sub>
                  <segment/>
                  <pi/>
                </sub>
              </sub>
              <cos>
                <pi/>
              </cos>
            </sub>
          </mul>
          <div>
            <cos>
              <mul>
                <cos>
                  <pi/>
                </cos>
                <mul>
                  <pi/>
                  <sin>
                    <div>
                      <const value="0.20527271689529014"/>
                      <const value="0.8327109488159687"/>
                    </div>
                  </sin>
                </mul>
              </mul>
            </cos>
            <sin>
              <add>
                <div>
                  <const value="0.12389767906443816"/>
                  <time/>
                </div>
                <pi/>
              </add>
            </sin>
          </div>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <sub>
          <segment/>
          <adf/>
        </sub>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="252.90215265359367">
    <horizontal>
      <sin>
        <add>
          <mul>
            <cos>
              <sin>
                <cos>
                  <cos>
                    <const value="1.4831562827526594"/>
                  </cos>
                </cos>
              </sin>
            </cos>
            <sub>
              <sub>
                <mul>
                  <add>
                    <div>
                      <const value="0.12389767906443816"/>
                      <time/>
                    </div>
                    <sin>
                      <add>
                        <const value="1.9788983257728054"/>
                        <pi/>
                      </add>
                    </sin>
                  </add>
                  <const value="1.0816099535911439"/>
                </mul>
                <sub>
                  <segment/>
                  <pi/>
                </sub>
              </sub>
              <cos>
                <pi/>
              </cos>
            </sub>
          </mul>
          <div>
            <cos>
              <mul>
                <cos>
                  <pi/>
                </cos>
                <mul>
                  <pi/>
                  <sin>
                    <div>
                      <const value="0.20527271689529014"/>
                      <const value="0.8327109488159687"/>
                    </div>
                  </sin>
                </mul>
              </mul>
            </cos>
            <sin>
              <add>
                <div>
                  <const value="0.12389767906443816"/>
                  <time/>
                </div>
                <pi/>
              </add>
            </sin>
          </div>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <sub>
          <segment/>
          <adf/>
        </sub>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="252.88385433500676">
    <horizontal>
      <sin>
        <add>
          <mul>
            <cos>
              <mul>
                <cos>
                  <pi/>
                </cos>
                <mul>
                  <pi/>
                  <sin>
                    <div>
                      <const value="0.20527271689529014"/>
                      <const value="0.8327109488159687"/>
                    </div>
                  </sin>
                </mul>
              </mul>
            </cos>
            <sub>
              <sub>
                <mul>
                  <sin>
                    <const value="1.3997979023326346"/>
                  </sin>
                  <sin>
                    <add>
                      <mul>
                        <sin>
                          <div>
                            <pi/>
                            <time/>
                          </div>
                        </sin>
                        <sin>
                          <div>
                            <const value="0.20527271689529014"/>
                            <const value="0.8327109488159687"/>
                          </div>
                        </sin>
                      </mul>
                      <mul>
                        <time/>
                        <const value="1.0816099535911439"/>
                      </mul>
                    </add>
                  </sin>
                </mul>
                <sub>
                  <segment/>
                  <pi/>
                </sub>
              </sub>
              <cos>
                <pi/>
              </cos>
            </sub>
          </mul>
          <div>
            <cos>
              <mul>
                <cos>
                  <pi/>
                </cos>
                <mul>
                  <pi/>
                  <sin>
                    <div>
                      <const value="0.20527271689529014"/>
                      <const value="0.8327109488159687"/>
                    </div>
                  </sin>
                </mul>
              </mul>
            </cos>
            <sin>
              <add>
                <div>
                  <const value="0.12389767906443816"/>
                  <time/>
                </div>
                <pi/>
              </add>
            </sin>
          </div>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <sub>
          <segment/>
          <adf/>
        </sub>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="252.75264243778727">
    <horizontal>
      <sin>
        <add>
          <mul>
            <cos>
              <mul>
                <cos>
                  <pi/>
                </cos>
                <mul>
                  <add>
                    <div>
                      <const value="0.12389767906443816"/>
                      <time/>
                    </div>
                    <sin>
                      <cos>
                        <cos>
                          <const value="1.4831562827526594"/>
                        </cos>
                      </cos>
                    </sin>
                  </add>
                  <const value="1.0816099535911439"/>
                </mul>
              </mul>
            </cos>
            <sub>
              <sub>
                <mul>
                  <cos>
                    <pi/>
                  </cos>
                  <mul>
                    <pi/>
                    <sin>
                      <div>
                        <const value="0.8327109488159687"/>
                        <const value="1.6186956426625965"/>
                      </div>
                    </sin>
                  </mul>
                </mul>
                <sub>
                  <segment/>
                  <pi/>
                </sub>
              </sub>
              <cos>
                <sin>
                  <time/>
                </sin>
              </cos>
            </sub>
          </mul>
          <div>
            <cos>
              <mul>
                <pi/>
                <sin>
                  <div>
                    <const value="0.20527271689529014"/>
                    <const value="0.8327109488159687"/>
                  </div>
                </sin>
              </mul>
            </cos>
            <sin>
              <add>
                <div>
                  <const value="0.12389767906443816"/>
                  <time/>
                </div>
                <pi/>
              </add>
            </sin>
          </div>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <mul>
            <cos>
              <sin>
                <adf/>
              </sin>
            </cos>
            <add>
              <mul>
                <const value="0.8866172226694722"/>
                <pi/>
              </mul>
              <sin>
                <div>
                  <pi/>
                  <adf/>
                </div>
              </sin>
            </add>
          </mul>
          <time/>
        </mul>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="248.56239598284807">
    <horizontal>
      <sin>
        <add>
          <mul>
            <cos>
              <mul>
                <cos>
                  <pi/>
                </cos>
                <mul>
                  <pi/>
                  <sin>
                    <div>
                      <const value="0.20527271689529014"/>
                      <const value="0.8327109488159687"/>
                    </div>
                  </sin>
                </mul>
              </mul>
            </cos>
            <sub>
              <sub>
                <mul>
                  <add>
                    <div>
                      <segment/>
                      <add>
                        <mul>
                          <time/>
                          <segment/>
                        </mul>
                        <mul>
                          <time/>
                          <segment/>
                        </mul>
                      </add>
                    </div>
                    <sin>
                      <cos>
                        <cos>
                          <const value="1.4831562827526594"/>
                        </cos>
                      </cos>
                    </sin>
                  </add>
                  <const value="1.0816099535911439"/>
                </mul>
                <sub>
                  <segment/>
                  <pi/>
                </sub>
              </sub>
              <cos>
                <mul>
                  <add>
                    <div>
                      <const value="0.12389767906443816"/>
                      <time/>
                    </div>
                    <pi/>
                  </add>
                  <const value="1.0816099535911439"/>
                </mul>
              </cos>
            </sub>
          </mul>
          <div>
            <cos>
              <mul>
                <cos>
                  <pi/>
                </cos>
                <mul>
                  <pi/>
                  <sin>
                    <div>
                      <const value="0.20527271689529014"/>
                      <const value="0.8327109488159687"/>
                    </div>
                  </sin>
                </mul>
              </mul>
            </cos>
            <sin>
              <add>
                <div>
                  <const value="0.12389767906443816"/>
                  <time/>
                </div>
                <pi/>
              </add>
            </sin>
          </div>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <sub>
          <segment/>
          <adf/>
        </sub>
        <adf/>
      </div>
    </vertical>
  </genotype>
</population>
