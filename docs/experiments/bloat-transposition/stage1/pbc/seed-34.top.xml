<population size="6">
  <genotype version="1" fitness="155.69742241044125">
    <horizontal>
      <cos>
        <add>
          <segment/>
          <add>
            <div>
              <const value="0.4121531501482356"/>
              <pi/>
            </div>
            <add>
              <cos>
                <sin>
                  <const value="1.8730275895275856"/>
                </sin>
              </cos>
              <sub>
                <sub>
                  <segment/>
                  <const value="1.2692161465324785"/>
                </sub>
                <div>
                  <time/>
                  <const value="0.4486423425661008"/>
                </div>
              </sub>
            </add>
          </add>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <const value="1.8227023850969746"/>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="99.68708939142046">
    <horizontal>
      <cos>
        <add>
          <cos>
            <sin>
              <const value="1.8730275895275856"/>
            </sin>
          </cos>
          <sub>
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
            <div>
              <time/>
              <const value="0.4486423425661008"/>
            </div>
          </sub>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <const value="1.8227023850969746"/>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="94.24538551952149">
    <horizontal>
      <sin>
        <sin>
          <sin>
            <cos>
              <add>
                <cos>
                  <sin>
                    <const value="1.8730275895275856"/>
                  </sin>
                </cos>
                <sub>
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
                  <div>
                    <time/>
                    <const value="0.4486423425661008"/>
                  </div>
                </sub>
              </add>
            </cos>
          </sin>
        </sin>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <add>
            <sub>
              <div>
                <const value="1.8227023850969746"/>
                <adf/>
              </div>
              <div>
                <adf/>
                <const value="0.3846172156473935"/>
              </div>
            </sub>
            <sin>
              <cos>
                <segment/>
              </cos>
            </sin>
          </add>
          <sin>
            <cos>
              <pi/>
            </cos>
          </sin>
        </mul>
        <mul>
          <sub>
            <cos>
              <cos>
                <adf/>
              </cos>
            </cos>
            <add>
              <cos>
                <time/>
              </cos>
              <sub>
                <segment/>
                <segment/>
              </sub>
            </add>
          </sub>
          <div>
            <cos>
              <sin>
                <const value="1.5779666571894615"/>
              </sin>
            </cos>
            <sub>
              <sub>
                <sin>
                  <time/>
                </sin>
                <sub>
                  <const value="1.3922791413222604"/>
                  <const value="1.8334170091277773"/>
                </sub>
              </sub>
              <add>
                <pi/>
                <sin>
                  <sub>
                    <time/>
                    <pi/>
                  </sub>
                </sin>
              </add>
            </sub>
          </div>
        </mul>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="91.2753281502582">
    <horizontal>
      <sin>
        <sin>
          <sin>
            <cos>
              <add>
                <cos>
                  <sin>
                    <const value="1.8730275895275856"/>
                  </sin>
                </cos>
                <sub>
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
                  <div>
                    <time/>
                    <const value="0.4486423425661008"/>
                  </div>
                </sub>
              </add>
            </cos>
          </sin>
        </sin>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <add>
            <sub>
              <div>
                <const value="1.609636900815556"/>
                <pi/>
              </div>
              <div>
                <adf/>
                <const value="0.3846172156473935"/>
              </div>
            </sub>
            <sin>
              <cos>
                <pi/>
              </cos>
            </sin>
          </add>
          <sin>
            <cos>
              <pi/>
            </cos>
          </sin>
        </mul>
        <mul>
          <sub>
            <cos>
              <cos>
                <adf/>
              </cos>
            </cos>
            <add>
              <cos>
                <time/>
              </cos>
              <sub>
                <segment/>
                <segment/>
              </sub>
            </add>
          </sub>
          <div>
            <cos>
              <sin>
                <const value="1.5779666571894615"/>
              </sin>
            </cos>
            <sub>
              <sub>
                <sin>
                  <time/>
                </sin>
                <sub>
                  <const value="1.3922791413222604"/>
                  <const value="1.8334170091277773"/>
                </sub>
              </sub>
              <add>
                <pi/>
                <sin>
                  <sub>
                    <time/>
                    <pi/>
                  </sub>
                </sin>
              </add>
            </sub>
          </div>
        </mul>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="86.95486497489476">
    <horizontal>
      <sin>
        <sin>
          <sin>
            <cos>
              <add>
                <cos>
                  <sin>
                    <segment/>
                  </sin>
                </cos>
                <sub>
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
                  <div>
                    <time/>
                    <const value="0.4486423425661008"/>
                  </div>
                </sub>
              </add>
            </cos>
          </sin>
        </sin>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <add>
            <sub>
              <div>
                <const value="1.609636900815556"/>
                <pi/>
              </div>
              <div>
                <adf/>
                <const value="0.3846172156473935"/>
              </div>
            </sub>
            <sin>
              <cos>
                <pi/>
              </cos>
            </sin>
          </add>
          <sin>
            <cos>
              <pi/>
            </cos>
          </sin>
        </mul>
        <mul>
          <sub>
            <cos>
              <cos>
                <adf/>
              </cos>
            </cos>
            <add>
              <cos>
                <time/>
              </cos>
              <sub>
                <segment/>
                <segment/>
              </sub>
            </add>
          </sub>
          <div>
            <cos>
              <sin>
                <const value="1.5779666571894615"/>
              </sin>
            </cos>
            <sub>
              <sub>
                <sin>
                  <time/>
                </sin>
                <sub>
                  <const value="1.3922791413222604"/>
                  <const value="1.8334170091277773"/>
                </sub>
              </sub>
              <add>
                <pi/>
                <sin>
                  <sub>
                    <time/>
                    <pi/>
                  </sub>
                </sin>
              </add>
            </sub>
          </div>
        </mul>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="86.82110743444416">
    <horizontal>
      <sin>
        <sin>
          <sin>
            <cos>
              <add>
                <cos>
                  <sin>
                    <const value="1.8730275895275856"/>
                  </sin>
                </cos>
                <sub>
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
                  <div>
                    <time/>
                    <const value="0.4486423425661008"/>
                  </div>
                </sub>
              </add>
            </cos>
          </sin>
        </sin>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <add>
            <sub>
              <div>
                <const value="1.609636900815556"/>
                <pi/>
              </div>
              <div>
                <adf/>
                <const value="0.3846172156473935"/>
              </div>
            </sub>
            <sin>
              <cos>
                <segment/>
              </cos>
            </sin>
          </add>
          <sin>
            <cos>
              <pi/>
            </cos>
          </sin>
        </mul>
        <mul>
          <sub>
            <cos>
              <cos>
                <adf/>
              </cos>
            </cos>
            <add>
              <cos>
                <time/>
              </cos>
              <sub>
                <segment/>
                <segment/>
              </sub>
            </add>
          </sub>
          <div>
            <cos>
              <sin>
                <const value="1.5779666571894615"/>
              </sin>
            </cos>
            <sub>
              <sub>
                <sin>
                  <time/>
                </sin>
                <sub>
                  <const value="1.3922791413222604"/>
                  <const value="1.8334170091277773"/>
                </sub>
              </sub>
              <add>
                <pi/>
                <sin>
                  <sub>
                    <time/>
                    <pi/>
                  </sub>
                </sin>
              </add>
            </sub>
          </div>
        </mul>
      </sub>
    </vertical>
  </genotype>
</population>
