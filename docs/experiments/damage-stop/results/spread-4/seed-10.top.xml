<population size="6">
  <genotype version="1" fitness="146.42428748318412" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <pi/>
            <segment/>
          </sub>
          <div>
            <add>
              <time/>
              <const value="0.9630431827121428"/>
            </add>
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
          <adf/>
          <pi/>
        </mul>
        <sub>
          <div>
            <const value="1.4159596372639005"/>
            <mul>
              <const value="0.085093510441828"/>
              <segment/>
            </mul>
          </div>
          <cos>
            <sub>
              <cos>
                <segment/>
              </cos>
              <mul>
                <const value="0.085093510441828"/>
                <segment/>
              </mul>
            </sub>
          </cos>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="146.24550681103685" gait="sidewinding">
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
          <mul>
            <adf/>
            <pi/>
          </mul>
          <sub>
            <div>
              <const value="1.3209380037964829"/>
              <const value="0.8210362094344625"/>
            </div>
            <cos>
              <mul>
                <segment/>
                <pi/>
              </mul>
            </cos>
          </sub>
        </mul>
        <sub>
          <const value="1.1003123123012972"/>
          <pi/>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="146.0513780266589" gait="sidewinding">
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
          <adf/>
          <pi/>
        </mul>
        <sub>
          <div>
            <const value="1.4159596372639005"/>
            <mul>
              <const value="0.085093510441828"/>
              <segment/>
            </mul>
          </div>
          <cos>
            <sub>
              <cos>
                <segment/>
              </cos>
              <mul>
                <const value="0.085093510441828"/>
                <sin>
                  <time/>
                </sin>
              </mul>
            </sub>
          </cos>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="145.49644978454745" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <pi/>
            <segment/>
          </sub>
          <div>
            <add>
              <time/>
              <const value="0.9630431827121428"/>
            </add>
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
          <adf/>
          <pi/>
        </mul>
        <sub>
          <div>
            <const value="1.4159596372639005"/>
            <mul>
              <const value="0.085093510441828"/>
              <segment/>
            </mul>
          </div>
          <cos>
            <cos>
              <time/>
            </cos>
          </cos>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="145.44545437310845" gait="sidewinding">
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
          <adf/>
          <pi/>
        </mul>
        <sub>
          <div>
            <const value="1.4159596372639005"/>
            <mul>
              <const value="0.085093510441828"/>
              <segment/>
            </mul>
          </div>
          <cos>
            <sub>
              <cos>
                <segment/>
              </cos>
              <mul>
                <const value="0.085093510441828"/>
                <segment/>
              </mul>
            </sub>
          </cos>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="145.0209873939167" gait="sidewinding">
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
          <adf/>
          <pi/>
        </mul>
        <sub>
          <div>
            <const value="1.4159596372639005"/>
            <mul>
              <const value="0.085093510441828"/>
              <segment/>
            </mul>
          </div>
          <cos>
            <sub>
              <cos>
                <const value="1.3209380037964829"/>
              </cos>
              <mul>
                <const value="0.085093510441828"/>
                <segment/>
              </mul>
            </sub>
          </cos>
        </sub>
      </mul>
    </vertical>
  </genotype>
</population>
