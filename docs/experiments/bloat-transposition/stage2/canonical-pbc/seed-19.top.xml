<population size="6">
  <genotype version="1" fitness="120.0">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sub>
              <div>
                <const value="0.09634028404319417"/>
                <const value="0.5016283854145918"/>
              </div>
              <add>
                <segment/>
                <time/>
              </add>
            </sub>
            <mul>
              <time/>
              <pi/>
            </mul>
          </sub>
          <mul>
            <time/>
            <pi/>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <sub>
            <sub>
              <sin>
                <const value="0.45654633937413314"/>
              </sin>
              <cos>
                <segment/>
              </cos>
            </sub>
            <segment/>
          </sub>
          <sin>
            <div>
              <pi/>
              <const value="0.5194619713090063"/>
            </div>
          </sin>
        </mul>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="-1.382148073225245" range="0.8948233308174649" threshold="0.5604703909472818"/>
  </genotype>
  <genotype version="1" fitness="111.84330003637044">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sub>
              <div>
                <const value="0.09634028404319417"/>
                <const value="0.5016283854145918"/>
              </div>
              <add>
                <segment/>
                <time/>
              </add>
            </sub>
            <mul>
              <time/>
              <pi/>
            </mul>
          </sub>
          <mul>
            <time/>
            <pi/>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <sub>
            <const value="1.736177919672332"/>
            <time/>
          </sub>
          <pi/>
        </mul>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="1.414816042312296" range="0.26648721328327707" threshold="0.02456811985032667"/>
  </genotype>
  <genotype version="1" fitness="111.84330003637044">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sub>
              <div>
                <const value="0.09634028404319417"/>
                <const value="0.5016283854145918"/>
              </div>
              <add>
                <segment/>
                <time/>
              </add>
            </sub>
            <mul>
              <time/>
              <pi/>
            </mul>
          </sub>
          <mul>
            <time/>
            <pi/>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <sub>
            <const value="1.736177919672332"/>
            <time/>
          </sub>
          <pi/>
        </mul>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="1.414816042312296" range="0.48787406693799895" threshold="0.02456811985032667"/>
  </genotype>
  <genotype version="1" fitness="111.84330003637044">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sub>
              <div>
                <const value="0.09634028404319417"/>
                <const value="0.5016283854145918"/>
              </div>
              <add>
                <segment/>
                <time/>
              </add>
            </sub>
            <mul>
              <time/>
              <pi/>
            </mul>
          </sub>
          <mul>
            <time/>
            <pi/>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <sub>
            <const value="1.736177919672332"/>
            <time/>
          </sub>
          <pi/>
        </mul>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="1.414816042312296" range="0.26648721328327707" threshold="0.564061382511852"/>
  </genotype>
  <genotype version="1" fitness="111.84330003637044">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sub>
              <div>
                <const value="0.09634028404319417"/>
                <const value="0.5016283854145918"/>
              </div>
              <add>
                <segment/>
                <time/>
              </add>
            </sub>
            <mul>
              <time/>
              <pi/>
            </mul>
          </sub>
          <mul>
            <time/>
            <pi/>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <sub>
            <const value="1.736177919672332"/>
            <time/>
          </sub>
          <pi/>
        </mul>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="1.414816042312296" range="0.647239618049296" threshold="0.40851750455989827"/>
  </genotype>
  <genotype version="1" fitness="111.84330003637044">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sub>
              <div>
                <const value="0.09634028404319417"/>
                <const value="0.5016283854145918"/>
              </div>
              <add>
                <segment/>
                <time/>
              </add>
            </sub>
            <mul>
              <time/>
              <pi/>
            </mul>
          </sub>
          <mul>
            <time/>
            <pi/>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <sub>
            <const value="1.736177919672332"/>
            <time/>
          </sub>
          <pi/>
        </mul>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="1.414816042312296" range="1.6454797878713174" threshold="0.6575686294651331"/>
  </genotype>
</population>
