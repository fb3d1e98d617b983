<population size="6">
  <genotype version="1" fitness="120.0">
    <horizontal>
      <cos>
        <add>
          <add>
            <sub>
              <add>
                <add>
                  <sub>
                    <add>
                      <sub>
                        <add>
                          <time/>
                          <segment/>
                        </add>
                        <sin>
                          <pi/>
                        </sin>
                      </sub>
                      <sin>
                        <time/>
                      </sin>
                    </add>
                    <sin>
                      <const value="1.4880510388193862"/>
                    </sin>
                  </sub>
                  <sin>
                    <const value="1.4880510388193862"/>
                  </sin>
                </add>
                <div>
                  <mul>
                    <time/>
                    <const value="0.7196207205037877"/>
                  </mul>
                  <mul>
                    <time/>
                    <const value="0.7196207205037877"/>
                  </mul>
                </div>
              </add>
              <const value="1.3269699375979978"/>
            </sub>
            <sin>
              <const value="1.4880510388193862"/>
            </sin>
          </add>
          <div>
            <mul>
              <time/>
              <const value="0.7196207205037877"/>
            </mul>
            <mul>
              <const value="0.741435601076345"/>
              <const value="0.15634177638391544"/>
            </mul>
          </div>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <add>
          <pi/>
          <cos>
            <adf/>
          </cos>
        </add>
        <adf/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="117.08270932162993">
    <horizontal>
      <cos>
        <add>
          <add>
            <sub>
              <add>
                <time/>
                <segment/>
              </add>
              <sin>
                <pi/>
              </sin>
            </sub>
            <sin>
              <const value="1.4880510388193862"/>
            </sin>
          </add>
          <div>
            <mul>
              <time/>
              <const value="0.7196207205037877"/>
            </mul>
            <mul>
              <const value="0.741435601076345"/>
              <const value="0.15634177638391544"/>
            </mul>
          </div>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <add>
          <pi/>
          <cos>
            <segment/>
          </cos>
        </add>
        <adf/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="117.08270932162993">
    <horizontal>
      <cos>
        <add>
          <add>
            <sub>
              <add>
                <segment/>
                <time/>
              </add>
              <sin>
                <pi/>
              </sin>
            </sub>
            <sin>
              <const value="1.4880510388193862"/>
            </sin>
          </add>
          <div>
            <mul>
              <time/>
              <const value="0.7196207205037877"/>
            </mul>
            <mul>
              <const value="0.741435601076345"/>
              <const value="0.15634177638391544"/>
            </mul>
          </div>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <add>
          <pi/>
          <cos>
            <segment/>
          </cos>
        </add>
        <adf/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="112.71022723459141">
    <horizontal>
      <cos>
        <add>
          <add>
            <sub>
              <add>
                <segment/>
                <time/>
              </add>
              <sin>
                <pi/>
              </sin>
            </sub>
            <sin>
              <add>
                <time/>
                <const value="0.17145134362375414"/>
              </add>
            </sin>
          </add>
          <div>
            <mul>
              <time/>
              <const value="0.7196207205037877"/>
            </mul>
            <mul>
              <sin>
                <const value="1.4880510388193862"/>
              </sin>
              <const value="0.15634177638391544"/>
            </mul>
          </div>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <add>
          <add>
            <adf/>
            <adf/>
          </add>
          <sub>
            <pi/>
            <adf/>
          </sub>
        </add>
        <adf/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="111.93400052625773">
    <horizontal>
      <cos>
        <add>
          <add>
            <sub>
              <add>
                <time/>
                <segment/>
              </add>
              <sin>
                <pi/>
              </sin>
            </sub>
            <sin>
              <add>
                <time/>
                <const value="0.17145134362375414"/>
              </add>
            </sin>
          </add>
          <div>
            <mul>
              <time/>
              <const value="0.7196207205037877"/>
            </mul>
            <mul>
              <sin>
                <const value="1.4880510388193862"/>
              </sin>
              <const value="0.15634177638391544"/>
            </mul>
          </div>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="111.93400052625773">
    <horizontal>
      <cos>
        <add>
          <add>
            <sub>
              <add>
                <segment/>
                <time/>
              </add>
              <sin>
                <pi/>
              </sin>
            </sub>
            <sin>
              <add>
                <time/>
                <const value="0.17145134362375414"/>
              </add>
            </sin>
          </add>
          <div>
            <mul>
              <time/>
              <const value="0.7196207205037877"/>
            </mul>
            <mul>
              <sin>
                <const value="1.4880510388193862"/>
              </sin>
              <const value="0.15634177638391544"/>
            </mul>
          </div>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
  </genotype>
</population>
