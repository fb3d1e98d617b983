<population size="6">
  <genotype version="1" fitness="44.53391194174213">
    <horizontal>
      <sin>
        <sub>
          <time/>
          <div>
            <segment/>
            <const value="1.9583398765171367"/>
          </div>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <adf/>
        <const value="1.1684092739733738"/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="44.173864327758885">
    <horizontal>
      <sin>
        <sub>
          <mul>
            <mul>
              <time/>
              <segment/>
            </mul>
            <const value="0.9021991570010626"/>
          </mul>
          <segment/>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <sin>
          <sub>
            <adf/>
            <time/>
          </sub>
        </sin>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="43.95488828289151">
    <horizontal>
      <sin>
        <sub>
          <time/>
          <div>
            <segment/>
            <const value="1.9583398765171367"/>
          </div>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <pi/>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="43.95488828289151">
    <horizontal>
      <sin>
        <sub>
          <time/>
          <div>
            <segment/>
            <const value="1.9583398765171367"/>
          </div>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <const value="1.1684092739733738"/>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="42.97696375546096">
    <horizontal>
      <sin>
        <sub>
          <mul>
            <time/>
            <add>
              <add>
                <add>
                  <const value="0.4454966768570663"/>
                  <time/>
                </add>
                <sin>
                  <pi/>
                </sin>
              </add>
              <sin>
                <pi/>
              </sin>
            </add>
          </mul>
          <segment/>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <div>
          <adf/>
          <mul>
            <mul>
              <const value="1.884842832823073"/>
              <segment/>
            </mul>
            <const value="1.6459373631021739"/>
          </mul>
        </div>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="42.87824184797273">
    <horizontal>
      <sin>
        <sub>
          <mul>
            <time/>
            <add>
              <time/>
              <const value="0.13950028660111125"/>
            </add>
          </mul>
          <segment/>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <adf/>
        <sub>
          <time/>
          <div>
            <adf/>
            <sub>
              <segment/>
              <const value="0.559568166262133"/>
            </sub>
          </div>
        </sub>
      </div>
    </vertical>
  </genotype>
</population>
