<population size="6">
  <genotype version="1" fitness="80.22183406648715" gait="undulation">
    <horizontal>
      <div>
        <cos>
          <sub>
            <sub>
              <pi/>
              <segment/>
            </sub>
            <div>
              <time/>
              <cos>
                <const value="1.3532737594188071"/>
              </cos>
            </div>
          </sub>
        </cos>
        <cos>
          <lrf/>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <cos>
          <mul>
            <adf/>
            <const value="0.5865597836000342"/>
          </mul>
        </cos>
        <mul>
          <mul>
            <adf/>
            <const value="0.5865597836000342"/>
          </mul>
          <time/>
        </mul>
      </mul>
    </vertical>
    <sensor orientation="0.7923832382122269" range="1.299303018704329" threshold="0.06495260623776189"/>
  </genotype>
  <genotype version="1" fitness="80.22183406648715" gait="undulation">
    <horizontal>
      <div>
        <cos>
          <sub>
            <sub>
              <pi/>
              <segment/>
            </sub>
            <div>
              <time/>
              <cos>
                <const value="1.3532737594188071"/>
              </cos>
            </div>
          </sub>
        </cos>
        <cos>
          <lrf/>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <cos>
          <mul>
            <adf/>
            <const value="0.5865597836000342"/>
          </mul>
        </cos>
        <mul>
          <mul>
            <adf/>
            <const value="0.5865597836000342"/>
          </mul>
          <time/>
        </mul>
      </mul>
    </vertical>
    <sensor orientation="0.7923832382122269" range="1.299303018704329" threshold="0.061619240655539406"/>
  </genotype>
  <genotype version="1" fitness="80.2218243010068" gait="undulation">
    <horizontal>
      <div>
        <cos>
          <sub>
            <sub>
              <pi/>
              <segment/>
            </sub>
            <div>
              <time/>
              <cos>
                <const value="1.3532737594188071"/>
              </cos>
            </div>
          </sub>
        </cos>
        <cos>
          <lrf/>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <cos>
            <mul>
              <adf/>
              <const value="0.5865597836000342"/>
            </mul>
          </cos>
          <mul>
            <adf/>
            <const value="0.5865597836000342"/>
          </mul>
        </mul>
        <time/>
      </mul>
    </vertical>
    <sensor orientation="0.7923832382122269" range="1.299303018704329" threshold="0.06495260623776189"/>
  </genotype>
  <genotype version="1" fitness="80.07720463659332" gait="undulation">
    <horizontal>
      <div>
        <cos>
          <sub>
            <sub>
              <pi/>
              <segment/>
            </sub>
            <div>
              <time/>
              <cos>
                <const value="1.3532737594188071"/>
              </cos>
            </div>
          </sub>
        </cos>
        <cos>
          <lrf/>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <adf/>
          <const value="0.5865597836000342"/>
        </mul>
        <time/>
      </mul>
    </vertical>
    <sensor orientation="0.7923832382122269" range="1.67062915473014" threshold="0.06495260623776189"/>
  </genotype>
  <genotype version="1" fitness="80.07720463659332" gait="undulation">
    <horizontal>
      <div>
        <cos>
          <sub>
            <sub>
              <pi/>
              <segment/>
            </sub>
            <div>
              <time/>
              <cos>
                <const value="1.3532737594188071"/>
              </cos>
            </div>
          </sub>
        </cos>
        <cos>
          <lrf/>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <cos>
          <mul>
            <cos>
              <mul>
                <cos>
                  <const value="0.5865597836000342"/>
                </cos>
                <const value="0.0"/>
              </mul>
            </cos>
            <const value="0.0"/>
          </mul>
        </cos>
        <mul>
          <mul>
            <adf/>
            <const value="0.5865597836000342"/>
          </mul>
          <time/>
        </mul>
      </mul>
    </vertical>
    <sensor orientation="0.7923832382122269" range="1.67062915473014" threshold="0.06495260623776189"/>
  </genotype>
  <genotype version="1" fitness="80.07720463659332" gait="undulation">
    <horizontal>
      <div>
        <cos>
          <sub>
            <sub>
              <pi/>
              <segment/>
            </sub>
            <div>
              <time/>
              <cos>
                <const value="1.3532737594188071"/>
              </cos>
            </div>
          </sub>
        </cos>
        <cos>
          <lrf/>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <cos>
          <mul>
            <cos>
              <mul>
                <cos>
                  <mul>
                    <cos>
                      <mul>
                        <adf/>
                        <const value="0.5865597836000342"/>
                      </mul>
                    </cos>
                    <const value="0.5865597836000342"/>
                  </mul>
                </cos>
                <const value="1.2969883125894281"/>
              </mul>
            </cos>
            <const value="0.0"/>
          </mul>
        </cos>
        <mul>
          <mul>
            <adf/>
            <const value="0.5865597836000342"/>
          </mul>
          <time/>
        </mul>
      </mul>
    </vertical>
    <sensor orientation="0.7923832382122269" range="1.67062915473014" threshold="0.06495260623776189"/>
  </genotype>
</population>
