<population size="6">
  <genotype version="1" fitness="100.26671511942158" gait="rolling">
    <horizontal>
      <cos>
        <add>
          <div>
            <time/>
            <const value="1.875513161124358"/>
          </div>
          <add>
            <div>
              <time/>
              <const value="0.4486423425661008"/>
            </div>
            <add>
              <time/>
              <time/>
            </add>
          </add>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <div>
          <adf/>
          <segment/>
        </div>
        <sin>
          <cos>
            <segment/>
          </cos>
        </sin>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="98.28919095381947" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <segment/>
            <time/>
          </sub>
          <div>
            <time/>
            <const value="0.4486423425661008"/>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="83.95604583359308" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <segment/>
            <time/>
          </sub>
          <div>
            <time/>
            <const value="0.4486423425661008"/>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <div>
          <adf/>
          <segment/>
        </div>
        <sin>
          <cos>
            <cos>
              <sin>
                <cos>
                  <const value="1.8227023850969746"/>
                </cos>
              </sin>
            </cos>
          </cos>
        </sin>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="82.55254633903978" gait="rolling">
    <horizontal>
      <cos>
        <add>
          <div>
            <time/>
            <const value="0.4486423425661008"/>
          </div>
          <add>
            <time/>
            <time/>
          </add>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <div>
          <adf/>
          <segment/>
        </div>
        <sin>
          <cos>
            <segment/>
          </cos>
        </sin>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="81.4457439229554" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <const value="1.5947716949739352"/>
            <segment/>
          </sub>
          <div>
            <time/>
            <const value="0.4486423425661008"/>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="80.80918288032056" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <segment/>
            <const value="0.5643789419183196"/>
          </sub>
          <div>
            <time/>
            <const value="0.4486423425661008"/>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
</population>
