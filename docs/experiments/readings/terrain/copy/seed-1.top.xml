<population size="6">
  <genotype version="1" fitness="174.57496121296484" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <const value="0.18640869226602064"/>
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
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <cos>
            <div>
              <div>
                <pi/>
                <const value="0.9836597922831019"/>
              </div>
              <const value="1.2265529677155385"/>
            </div>
          </cos>
          <adf/>
        </mul>
        <pi/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="170.85039088806388" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <const value="0.18640869226602064"/>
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
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <cos>
            <sin>
              <sin>
                <pi/>
              </sin>
            </sin>
          </cos>
          <adf/>
        </mul>
        <pi/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="170.2958716805766" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <const value="0.18640869226602064"/>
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
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <cos>
            <div>
              <div>
                <pi/>
                <const value="0.9836597922831019"/>
              </div>
              <const value="1.1693953364763352"/>
            </div>
          </cos>
          <adf/>
        </mul>
        <pi/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="169.8028195897517" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <const value="0.18640869226602064"/>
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
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <cos>
            <div>
              <mul>
                <cos>
                  <const value="1.3339018501863729"/>
                </cos>
                <adf/>
              </mul>
              <const value="1.2265529677155385"/>
            </div>
          </cos>
          <adf/>
        </mul>
        <pi/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="168.0950960923423" gait="sidewinding">
    <horizontal>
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
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <cos>
            <div>
              <div>
                <pi/>
                <const value="0.9836597922831019"/>
              </div>
              <const value="1.2265529677155385"/>
            </div>
          </cos>
          <adf/>
        </mul>
        <pi/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="167.52182294573393" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <const value="1.3444873440521428"/>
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
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <cos>
            <const value="0.1803816918861585"/>
          </cos>
          <adf/>
        </mul>
        <sub>
          <pi/>
          <sin>
            <adf/>
          </sin>
        </sub>
      </mul>
    </vertical>
  </genotype>
</population>
