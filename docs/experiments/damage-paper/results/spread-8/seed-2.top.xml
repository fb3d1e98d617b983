<population size="6">
  <genotype version="1" fitness="73.3930108746837" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <const value="0.8222670566925059"/>
          <add>
            <time/>
            <add>
              <const value="0.43356786281993176"/>
              <add>
                <time/>
                <add>
                  <time/>
                  <add>
                    <sub>
                      <const value="0.9477216009181264"/>
                      <time/>
                    </sub>
                    <time/>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <adf/>
          <sub>
            <const value="0.16620624971465414"/>
            <adf/>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="72.47252040298825" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <const value="0.43356786281993176"/>
          <add>
            <time/>
            <add>
              <time/>
              <time/>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <adf/>
          <sub>
            <const value="0.16620624971465414"/>
            <adf/>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="71.81822244922652" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <time/>
              <add>
                <time/>
                <add>
                  <const value="0.8222670566925059"/>
                  <const value="0.7849044978529081"/>
                </add>
              </add>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <add>
            <adf/>
            <const value="1.3209380037964829"/>
          </add>
          <pi/>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="71.81822244922652" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <time/>
              <add>
                <time/>
                <add>
                  <const value="0.8222670566925059"/>
                  <const value="0.7849044978529081"/>
                </add>
              </add>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <cos>
            <const value="1.3209380037964829"/>
          </cos>
          <sub>
            <const value="1.447360879033328"/>
            <cos>
              <const value="1.3209380037964829"/>
            </cos>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="70.9947305233864" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <time/>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <adf/>
          <sub>
            <const value="0.16620624971465414"/>
            <adf/>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="69.8522291408597" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <time/>
              <add>
                <pi/>
                <const value="0.43356786281993176"/>
              </add>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <cos>
            <const value="1.3209380037964829"/>
          </cos>
          <sub>
            <const value="0.16620624971465414"/>
            <adf/>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
</population>
