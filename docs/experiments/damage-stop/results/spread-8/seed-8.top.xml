<population size="6">
  <genotype version="1" fitness="80.39758559064892" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <cos>
                <cos>
                  <cos>
                    <pi/>
                  </cos>
                </cos>
              </cos>
              <time/>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <cos>
            <sub>
              <cos>
                <const value="1.3209380037964829"/>
              </cos>
              <segment/>
            </sub>
          </cos>
          <sub>
            <div>
              <add>
                <pi/>
                <segment/>
              </add>
              <add>
                <segment/>
                <const value="1.9714249622689397"/>
              </add>
            </div>
            <cos>
              <const value="1.3209380037964829"/>
            </cos>
          </sub>
        </add>
        <mul>
          <sub>
            <adf/>
            <const value="0.5142298240760657"/>
          </sub>
          <pi/>
        </mul>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="76.98949612587577" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <sin>
                <time/>
              </sin>
              <time/>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <cos>
            <sub>
              <cos>
                <const value="0.6281478539087098"/>
              </cos>
              <segment/>
            </sub>
          </cos>
          <sub>
            <div>
              <add>
                <pi/>
                <segment/>
              </add>
              <add>
                <segment/>
                <const value="1.9714249622689397"/>
              </add>
            </div>
            <cos>
              <const value="1.3209380037964829"/>
            </cos>
          </sub>
        </add>
        <mul>
          <sub>
            <adf/>
            <const value="0.5142298240760657"/>
          </sub>
          <pi/>
        </mul>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="76.10816804882458" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <sin>
                <time/>
              </sin>
              <time/>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <cos>
            <sub>
              <const value="1.5840894519365598"/>
              <pi/>
            </sub>
          </cos>
          <sub>
            <adf/>
            <cos>
              <const value="1.3209380037964829"/>
            </cos>
          </sub>
        </add>
        <mul>
          <sub>
            <adf/>
            <const value="0.5142298240760657"/>
          </sub>
          <pi/>
        </mul>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="74.66486391352568" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <sin>
                <pi/>
              </sin>
              <time/>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <cos>
            <sub>
              <const value="1.5840894519365598"/>
              <pi/>
            </sub>
          </cos>
          <sub>
            <adf/>
            <cos>
              <const value="1.3209380037964829"/>
            </cos>
          </sub>
        </add>
        <mul>
          <sub>
            <adf/>
            <const value="0.5142298240760657"/>
          </sub>
          <pi/>
        </mul>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="71.61945199719783" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <sin>
                <time/>
              </sin>
              <time/>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <cos>
            <const value="0.6281478539087098"/>
          </cos>
          <sub>
            <adf/>
            <const value="0.5142298240760657"/>
          </sub>
        </add>
        <mul>
          <sub>
            <adf/>
            <const value="0.5142298240760657"/>
          </sub>
          <pi/>
        </mul>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="71.34568298812543" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <sin>
                <time/>
              </sin>
              <time/>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <cos>
            <sub>
              <cos>
                <const value="0.6281478539087098"/>
              </cos>
              <const value="0.5705868481868177"/>
            </sub>
          </cos>
          <sub>
            <div>
              <add>
                <cos>
                  <const value="1.3209380037964829"/>
                </cos>
                <sub>
                  <adf/>
                  <const value="0.5142298240760657"/>
                </sub>
              </add>
              <add>
                <segment/>
                <const value="1.9714249622689397"/>
              </add>
            </div>
            <cos>
              <const value="1.3209380037964829"/>
            </cos>
          </sub>
        </add>
        <mul>
          <sub>
            <adf/>
            <const value="0.5142298240760657"/>
          </sub>
          <pi/>
        </mul>
      </div>
    </vertical>
  </genotype>
</population>
