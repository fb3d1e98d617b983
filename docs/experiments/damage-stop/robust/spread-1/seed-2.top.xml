<population size="6">
  <genotype version="1" fitness="207.7818616147484" gait="tumbling">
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
                    <segment/>
                    <const value="1.7306323622997986"/>
                  </div>
                  <segment/>
                </sub>
                <sin>
                  <add>
                    <time/>
                    <add>
                      <segment/>
                      <time/>
                    </add>
                  </add>
                </sin>
              </sub>
            </add>
            <mul>
              <div>
                <time/>
                <cos>
                  <const value="1.3532737594188071"/>
                </cos>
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
                <const value="1.782254574746251"/>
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
          <const value="1.4661089754538856"/>
        </cos>
      </sub>
    </horizontal>
    <vertical>
      <sub>
        <add>
          <adf/>
          <segment/>
        </add>
        <segment/>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="201.36947494111064" gait="tumbling">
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
                  <div>
                    <time/>
                    <cos>
                      <const value="1.4661089754538856"/>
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
                <pi/>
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
                <const value="1.782254574746251"/>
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
      <add>
        <mul>
          <const value="1.8532880965181928"/>
          <time/>
        </mul>
        <sub>
          <add>
            <time/>
            <adf/>
          </add>
          <sin>
            <time/>
          </sin>
        </sub>
      </add>
    </vertical>
  </genotype>
  <genotype version="1" fitness="200.7819403744969" gait="tumbling">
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
                      <const value="1.4661089754538856"/>
                    </cos>
                  </div>
                  <segment/>
                </sub>
                <sin>
                  <add>
                    <time/>
                    <add>
                      <segment/>
                      <time/>
                    </add>
                  </add>
                </sin>
              </sub>
            </add>
            <mul>
              <div>
                <pi/>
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
                <const value="1.782254574746251"/>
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
          <const value="1.4661089754538856"/>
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
  <genotype version="1" fitness="200.7819403744969" gait="tumbling">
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
                      <const value="1.4661089754538856"/>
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
                <pi/>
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
                <const value="1.782254574746251"/>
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
          <const value="1.4661089754538856"/>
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
  <genotype version="1" fitness="200.3708969766984" gait="tumbling">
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
                      <const value="1.4661089754538856"/>
                    </cos>
                  </div>
                  <segment/>
                </sub>
                <sin>
                  <add>
                    <time/>
                    <segment/>
                  </add>
                </sin>
              </sub>
            </add>
            <mul>
              <div>
                <pi/>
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
                <const value="1.782254574746251"/>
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
            <cos>
              <time/>
            </cos>
          </cos>
        </cos>
      </sub>
    </horizontal>
    <vertical>
      <sub>
        <sin>
          <sub>
            <sin>
              <time/>
            </sin>
            <adf/>
          </sub>
        </sin>
        <adf/>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="200.10720904231857" gait="tumbling">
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
                      <const value="1.4661089754538856"/>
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
                <pi/>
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
                <const value="1.782254574746251"/>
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
      <add>
        <mul>
          <const value="1.8532880965181928"/>
          <time/>
        </mul>
        <sub>
          <const value="1.954964702785816"/>
          <adf/>
        </sub>
      </add>
    </vertical>
  </genotype>
</population>
