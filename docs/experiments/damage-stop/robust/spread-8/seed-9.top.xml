<population size="6">
  <genotype version="1" fitness="103.58989747399325" gait="rolling">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <time/>
            <pi/>
          </mul>
          <sub>
            <sin>
              <mul>
                <const value="0.21921900274528205"/>
                <segment/>
              </mul>
            </sin>
            <time/>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <const value="0.5865597836000342"/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="81.11141614552459" gait="rolling">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <time/>
            <pi/>
          </mul>
          <div>
            <pi/>
            <segment/>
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
          <div>
            <adf/>
            <pi/>
          </div>
        </mul>
        <sub>
          <add>
            <sin>
              <cos>
                <const value="1.3209380037964829"/>
              </cos>
            </sin>
            <add>
              <sin>
                <cos>
                  <const value="1.3209380037964829"/>
                </cos>
              </sin>
              <add>
                <sub>
                  <div>
                    <sub>
                      <adf/>
                      <const value="0.5024998499105309"/>
                    </sub>
                    <mul>
                      <adf/>
                      <const value="0.48364931778747966"/>
                    </mul>
                  </div>
                  <cos>
                    <const value="1.3209380037964829"/>
                  </cos>
                </sub>
                <div>
                  <pi/>
                  <adf/>
                </div>
              </add>
            </add>
          </add>
          <sub>
            <div>
              <time/>
              <const value="0.09592059341197912"/>
            </div>
            <cos>
              <const value="1.5328784132290818"/>
            </cos>
          </sub>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="80.88169654390275" gait="rolling">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <time/>
            <pi/>
          </mul>
          <div>
            <pi/>
            <segment/>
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
          <div>
            <adf/>
            <pi/>
          </div>
        </mul>
        <sub>
          <add>
            <sin>
              <cos>
                <const value="1.5328784132290818"/>
              </cos>
            </sin>
            <add>
              <sub>
                <div>
                  <sub>
                    <adf/>
                    <const value="0.5024998499105309"/>
                  </sub>
                  <mul>
                    <adf/>
                    <const value="0.48364931778747966"/>
                  </mul>
                </div>
                <cos>
                  <const value="1.3209380037964829"/>
                </cos>
              </sub>
              <div>
                <pi/>
                <adf/>
              </div>
            </add>
          </add>
          <sub>
            <div>
              <time/>
              <const value="0.09592059341197912"/>
            </div>
            <cos>
              <const value="0.1803816918861585"/>
            </cos>
          </sub>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="80.88169654390275" gait="rolling">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <pi/>
            <time/>
          </mul>
          <div>
            <pi/>
            <segment/>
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
          <div>
            <adf/>
            <pi/>
          </div>
        </mul>
        <sub>
          <add>
            <sin>
              <cos>
                <const value="1.5328784132290818"/>
              </cos>
            </sin>
            <add>
              <sub>
                <div>
                  <sub>
                    <adf/>
                    <const value="0.5024998499105309"/>
                  </sub>
                  <mul>
                    <adf/>
                    <const value="0.48364931778747966"/>
                  </mul>
                </div>
                <cos>
                  <const value="1.3209380037964829"/>
                </cos>
              </sub>
              <div>
                <pi/>
                <adf/>
              </div>
            </add>
          </add>
          <sub>
            <div>
              <time/>
              <const value="0.09592059341197912"/>
            </div>
            <cos>
              <const value="0.1803816918861585"/>
            </cos>
          </sub>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="80.82961825753806" gait="rolling">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <time/>
            <pi/>
          </mul>
          <div>
            <pi/>
            <segment/>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <cos>
            <const value="0.18649300747840392"/>
          </cos>
          <div>
            <adf/>
            <pi/>
          </div>
        </mul>
        <sub>
          <add>
            <sin>
              <cos>
                <adf/>
              </cos>
            </sin>
            <add>
              <sub>
                <div>
                  <sub>
                    <adf/>
                    <const value="0.5024998499105309"/>
                  </sub>
                  <mul>
                    <adf/>
                    <const value="0.48364931778747966"/>
                  </mul>
                </div>
                <cos>
                  <time/>
                </cos>
              </sub>
              <div>
                <pi/>
                <adf/>
              </div>
            </add>
          </add>
          <sub>
            <div>
              <time/>
              <const value="0.09592059341197912"/>
            </div>
            <cos>
              <const value="0.8210362094344625"/>
            </cos>
          </sub>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="80.80436755255865" gait="rolling">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <pi/>
            <time/>
          </mul>
          <div>
            <pi/>
            <segment/>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <cos>
            <cos>
              <sub>
                <cos>
                  <const value="0.1803816918861585"/>
                </cos>
                <div>
                  <time/>
                  <const value="0.09592059341197912"/>
                </div>
              </sub>
            </cos>
          </cos>
          <div>
            <adf/>
            <pi/>
          </div>
        </mul>
        <sub>
          <add>
            <sin>
              <cos>
                <adf/>
              </cos>
            </sin>
            <add>
              <sub>
                <div>
                  <sub>
                    <adf/>
                    <const value="0.5024998499105309"/>
                  </sub>
                  <mul>
                    <adf/>
                    <const value="0.48364931778747966"/>
                  </mul>
                </div>
                <cos>
                  <const value="1.3209380037964829"/>
                </cos>
              </sub>
              <div>
                <pi/>
                <adf/>
              </div>
            </add>
          </add>
          <sub>
            <div>
              <time/>
              <const value="0.09592059341197912"/>
            </div>
            <cos>
              <const value="1.5328784132290818"/>
            </cos>
          </sub>
        </sub>
      </mul>
    </vertical>
  </genotype>
</population>
