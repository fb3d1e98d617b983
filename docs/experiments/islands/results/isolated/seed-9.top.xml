<population size="6">
  <genotype version="1" fitness="262.5489118821802" gait="tumbling">
    <horizontal>
      <mul>
        <sin>
          <sin>
            <div>
              <pi/>
              <pi/>
            </div>
          </sin>
        </sin>
        <sin>
          <mul>
            <sub>
              <mul>
                <add>
                  <const value="0.20154444475074063"/>
                  <segment/>
                </add>
                <const value="1.8413993892852158"/>
              </mul>
              <time/>
            </sub>
            <pi/>
          </mul>
        </sin>
      </mul>
    </horizontal>
    <vertical>
      <div>
        <adf/>
        <cos>
          <const value="0.09838732599869315"/>
        </cos>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="249.61990301981345" gait="tumbling">
    <horizontal>
      <mul>
        <sin>
          <sin>
            <div>
              <pi/>
              <pi/>
            </div>
          </sin>
        </sin>
        <sin>
          <mul>
            <sub>
              <mul>
                <add>
                  <const value="1.7373998643124644"/>
                  <segment/>
                </add>
                <const value="1.8413993892852158"/>
              </mul>
              <time/>
            </sub>
            <pi/>
          </mul>
        </sin>
      </mul>
    </horizontal>
    <vertical>
      <div>
        <adf/>
        <cos>
          <cos>
            <add>
              <const value="1.9827590834442388"/>
              <pi/>
            </add>
          </cos>
        </cos>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="249.41816759446408" gait="tumbling">
    <horizontal>
      <mul>
        <sin>
          <sin>
            <div>
              <pi/>
              <pi/>
            </div>
          </sin>
        </sin>
        <sin>
          <mul>
            <sub>
              <mul>
                <add>
                  <const value="0.20154444475074063"/>
                  <segment/>
                </add>
                <const value="1.8413993892852158"/>
              </mul>
              <time/>
            </sub>
            <pi/>
          </mul>
        </sin>
      </mul>
    </horizontal>
    <vertical>
      <div>
        <adf/>
        <cos>
          <cos>
            <add>
              <const value="1.7909634367566536"/>
              <pi/>
            </add>
          </cos>
        </cos>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="241.6578282210528" gait="tumbling">
    <horizontal>
      <mul>
        <sin>
          <sin>
            <div>
              <pi/>
              <pi/>
            </div>
          </sin>
        </sin>
        <sin>
          <mul>
            <sub>
              <mul>
                <add>
                  <const value="0.20154444475074063"/>
                  <segment/>
                </add>
                <const value="1.8413993892852158"/>
              </mul>
              <time/>
            </sub>
            <pi/>
          </mul>
        </sin>
      </mul>
    </horizontal>
    <vertical>
      <div>
        <adf/>
        <cos>
          <cos>
            <add>
              <const value="1.9827590834442388"/>
              <pi/>
            </add>
          </cos>
        </cos>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="238.73818327071433" gait="tumbling">
    <horizontal>
      <mul>
        <pi/>
        <sin>
          <mul>
            <sub>
              <mul>
                <add>
                  <const value="0.20154444475074063"/>
                  <add>
                    <const value="1.7373998643124644"/>
                    <segment/>
                  </add>
                </add>
                <sin>
                  <const value="0.20154444475074063"/>
                </sin>
              </mul>
              <time/>
            </sub>
            <pi/>
          </mul>
        </sin>
      </mul>
    </horizontal>
    <vertical>
      <div>
        <adf/>
        <cos>
          <const value="1.9827590834442388"/>
        </cos>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="238.7381832310009" gait="tumbling">
    <horizontal>
      <mul>
        <pi/>
        <sin>
          <mul>
            <sub>
              <mul>
                <add>
                  <const value="0.20154444475074063"/>
                  <add>
                    <const value="1.7373998643124644"/>
                    <segment/>
                  </add>
                </add>
                <sin>
                  <const value="0.20154444475074063"/>
                </sin>
              </mul>
              <time/>
            </sub>
            <pi/>
          </mul>
        </sin>
      </mul>
    </horizontal>
    <vertical>
      <div>
        <adf/>
        <cos>
          <add>
            <const value="1.9827590834442388"/>
            <pi/>
          </add>
        </cos>
      </div>
    </vertical>
  </genotype>
</population>
