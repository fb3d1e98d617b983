<population size="6">
  <genotype version="1" fitness="93.06648600674498" gait="rolling">
    <horizontal>
      <sin>
        <div>
          <add>
            <mul>
              <time/>
              <const value="1.4661089754538856"/>
            </mul>
            <div>
              <cos>
                <pi/>
              </cos>
              <add>
                <mul>
                  <pi/>
                  <const value="0.5733234249649499"/>
                </mul>
                <mul>
                  <segment/>
                  <const value="1.7775711474310756"/>
                </mul>
              </add>
            </div>
          </add>
          <sin>
            <cos>
              <const value="1.1837278690006805"/>
            </cos>
          </sin>
        </div>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <segment/>
          <pi/>
        </mul>
        <div>
          <cos>
            <sub>
              <mul>
                <pi/>
                <adf/>
              </mul>
              <mul>
                <sub>
                  <adf/>
                  <adf/>
                </sub>
                <div>
                  <segment/>
                  <segment/>
                </div>
              </mul>
            </sub>
          </cos>
          <adf/>
        </div>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="92.43390297553844" gait="rolling">
    <horizontal>
      <sin>
        <div>
          <add>
            <mul>
              <time/>
              <const value="1.4661089754538856"/>
            </mul>
            <div>
              <cos>
                <pi/>
              </cos>
              <add>
                <mul>
                  <pi/>
                  <const value="0.5733234249649499"/>
                </mul>
                <mul>
                  <segment/>
                  <const value="1.7775711474310756"/>
                </mul>
              </add>
            </div>
          </add>
          <sin>
            <cos>
              <const value="1.1837278690006805"/>
            </cos>
          </sin>
        </div>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <segment/>
          <pi/>
        </mul>
        <div>
          <cos>
            <const value="0.5012203620113118"/>
          </cos>
          <adf/>
        </div>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="92.43390297553844" gait="rolling">
    <horizontal>
      <sin>
        <div>
          <add>
            <mul>
              <time/>
              <const value="1.4661089754538856"/>
            </mul>
            <div>
              <cos>
                <pi/>
              </cos>
              <add>
                <mul>
                  <pi/>
                  <const value="0.5733234249649499"/>
                </mul>
                <mul>
                  <segment/>
                  <const value="1.7775711474310756"/>
                </mul>
              </add>
            </div>
          </add>
          <sin>
            <cos>
              <const value="1.1837278690006805"/>
            </cos>
          </sin>
        </div>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <segment/>
          <pi/>
        </mul>
        <div>
          <pi/>
          <adf/>
        </div>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="92.43390297553844" gait="rolling">
    <horizontal>
      <sin>
        <div>
          <add>
            <mul>
              <time/>
              <const value="1.4661089754538856"/>
            </mul>
            <div>
              <cos>
                <pi/>
              </cos>
              <add>
                <mul>
                  <pi/>
                  <const value="0.5733234249649499"/>
                </mul>
                <mul>
                  <segment/>
                  <const value="1.7775711474310756"/>
                </mul>
              </add>
            </div>
          </add>
          <sin>
            <cos>
              <const value="1.1837278690006805"/>
            </cos>
          </sin>
        </div>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <segment/>
          <pi/>
        </mul>
        <div>
          <const value="0.4453762453394916"/>
          <adf/>
        </div>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="92.06915225471941" gait="rolling">
    <horizontal>
      <sin>
        <div>
          <add>
            <mul>
              <time/>
              <const value="1.4661089754538856"/>
            </mul>
            <div>
              <cos>
                <pi/>
              </cos>
              <add>
                <mul>
                  <time/>
                  <const value="0.9850604941661578"/>
                </mul>
                <mul>
                  <segment/>
                  <const value="1.7775711474310756"/>
                </mul>
              </add>
            </div>
          </add>
          <sin>
            <cos>
              <const value="1.1837278690006805"/>
            </cos>
          </sin>
        </div>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <segment/>
          <pi/>
        </mul>
        <div>
          <cos>
            <const value="0.5012203620113118"/>
          </cos>
          <adf/>
        </div>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="78.09286732071727" gait="rolling">
    <horizontal>
      <sin>
        <div>
          <add>
            <mul>
              <time/>
              <const value="1.4661089754538856"/>
            </mul>
            <div>
              <cos>
                <pi/>
              </cos>
              <add>
                <mul>
                  <pi/>
                  <const value="0.5733234249649499"/>
                </mul>
                <mul>
                  <segment/>
                  <const value="1.3154440011289528"/>
                </mul>
              </add>
            </div>
          </add>
          <sin>
            <cos>
              <const value="1.1837278690006805"/>
            </cos>
          </sin>
        </div>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <segment/>
          <pi/>
        </mul>
        <div>
          <pi/>
          <adf/>
        </div>
      </mul>
    </vertical>
  </genotype>
</population>
