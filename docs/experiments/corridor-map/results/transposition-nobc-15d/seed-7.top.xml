<population size="6">
  <genotype version="1" fitness="84.5275236567789" gait="rolling">
    <horizontal>
      <div>
        <mul>
          <const value="1.0730707007811027"/>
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
        </mul>
        <cos>
          <const value="0.0"/>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <const value="0.8765131363530418"/>
        <mul>
          <cos>
            <const value="0.1803816918861585"/>
          </cos>
          <mul>
            <cos>
              <mul>
                <adf/>
                <const value="0.003665690512251407"/>
              </mul>
            </cos>
            <mul>
              <adf/>
              <time/>
            </mul>
          </mul>
        </mul>
      </mul>
    </vertical>
    <sensor orientation="-1.2329090881991092" range="0.9882450358696808" threshold="0.5466039493272242"/>
  </genotype>
  <genotype version="1" fitness="84.5275236567789" gait="rolling">
    <horizontal>
      <div>
        <mul>
          <const value="1.0730707007811027"/>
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
        </mul>
        <cos>
          <mul>
            <lrf/>
            <const value="0.0"/>
          </mul>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <const value="0.8765131363530418"/>
        <mul>
          <cos>
            <const value="0.1803816918861585"/>
          </cos>
          <mul>
            <cos>
              <mul>
                <adf/>
                <const value="0.003665690512251407"/>
              </mul>
            </cos>
            <mul>
              <adf/>
              <time/>
            </mul>
          </mul>
        </mul>
      </mul>
    </vertical>
    <sensor orientation="-1.2329090881991092" range="0.3978741544591319" threshold="0.062458730879319996"/>
  </genotype>
  <genotype version="1" fitness="84.5275236567789" gait="rolling">
    <horizontal>
      <div>
        <mul>
          <const value="1.0730707007811027"/>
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
        </mul>
        <cos>
          <mul>
            <lrf/>
            <const value="0.0"/>
          </mul>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <const value="0.8765131363530418"/>
        <mul>
          <cos>
            <const value="0.1803816918861585"/>
          </cos>
          <mul>
            <cos>
              <mul>
                <adf/>
                <const value="0.003665690512251407"/>
              </mul>
            </cos>
            <mul>
              <adf/>
              <time/>
            </mul>
          </mul>
        </mul>
      </mul>
    </vertical>
    <sensor orientation="-1.2329090881991092" range="0.9882450358696808" threshold="0.5466039493272242"/>
  </genotype>
  <genotype version="1" fitness="84.5275236567789" gait="rolling">
    <horizontal>
      <div>
        <mul>
          <const value="1.0730707007811027"/>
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
        </mul>
        <cos>
          <mul>
            <lrf/>
            <const value="0.0"/>
          </mul>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <const value="0.8765131363530418"/>
        <mul>
          <cos>
            <const value="0.1803816918861585"/>
          </cos>
          <mul>
            <cos>
              <mul>
                <adf/>
                <const value="0.003665690512251407"/>
              </mul>
            </cos>
            <mul>
              <adf/>
              <time/>
            </mul>
          </mul>
        </mul>
      </mul>
    </vertical>
    <sensor orientation="-1.2329090881991092" range="0.9882450358696808" threshold="0.062458730879319996"/>
  </genotype>
  <genotype version="1" fitness="84.5275236567789" gait="rolling">
    <horizontal>
      <div>
        <mul>
          <const value="1.0730707007811027"/>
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
        </mul>
        <cos>
          <mul>
            <lrf/>
            <const value="0.0"/>
          </mul>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <const value="0.8765131363530418"/>
        <mul>
          <cos>
            <const value="0.1803816918861585"/>
          </cos>
          <mul>
            <cos>
              <mul>
                <adf/>
                <const value="0.003665690512251407"/>
              </mul>
            </cos>
            <mul>
              <adf/>
              <time/>
            </mul>
          </mul>
        </mul>
      </mul>
    </vertical>
    <sensor orientation="-1.2329090881991092" range="0.9882450358696808" threshold="0.6096113353190725"/>
  </genotype>
  <genotype version="1" fitness="84.5275236567789" gait="rolling">
    <horizontal>
      <div>
        <mul>
          <const value="1.0730707007811027"/>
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
        </mul>
        <cos>
          <mul>
            <lrf/>
            <const value="0.0"/>
          </mul>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <const value="0.8765131363530418"/>
        <mul>
          <cos>
            <const value="0.1803816918861585"/>
          </cos>
          <mul>
            <cos>
              <mul>
                <adf/>
                <const value="0.003665690512251407"/>
              </mul>
            </cos>
            <mul>
              <adf/>
              <time/>
            </mul>
          </mul>
        </mul>
      </mul>
    </vertical>
    <sensor orientation="-1.2329090881991092" range="1.721588731355178" threshold="0.3303910614728589"/>
  </genotype>
</population>
