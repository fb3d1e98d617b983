<population size="6">
  <genotype version="1" fitness="100.43003082790692">
    <horizontal>
      <sin>
        <sub>
          <div>
            <time/>
            <const value="0.342791845501379"/>
          </div>
          <sub>
            <segment/>
            <time/>
          </sub>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <div>
          <adf/>
          <const value="0.17715605536488233"/>
        </div>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="94.71765548495193">
    <horizontal>
      <sin>
        <sub>
          <div>
            <segment/>
            <const value="1.5676373563350032"/>
          </div>
          <sub>
            <div>
              <sin>
                <time/>
              </sin>
              <const value="0.2953651183933603"/>
            </div>
            <time/>
          </sub>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <sin>
          <adf/>
        </sin>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="88.32073607447491">
    <horizontal>
      <sin>
        <sub>
          <div>
            <segment/>
            <const value="1.5676373563350032"/>
          </div>
          <sub>
            <div>
              <sin>
                <time/>
              </sin>
              <const value="0.2953651183933603"/>
            </div>
            <time/>
          </sub>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <div>
          <adf/>
          <const value="1.404744866081872"/>
        </div>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="83.04940460613592">
    <horizontal>
      <sin>
        <sub>
          <div>
            <segment/>
            <const value="1.5676373563350032"/>
          </div>
          <sub>
            <div>
              <sin>
                <pi/>
              </sin>
              <const value="0.2953651183933603"/>
            </div>
            <time/>
          </sub>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <adf/>
        <const value="1.8643921307846756"/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="81.77708123617694">
    <horizontal>
      <sin>
        <sub>
          <segment/>
          <add>
            <sub>
              <time/>
              <segment/>
            </sub>
            <time/>
          </add>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <cos>
          <div>
            <adf/>
            <adf/>
          </div>
        </cos>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="81.5349581141664">
    <horizontal>
      <sin>
        <sub>
          <div>
            <segment/>
            <const value="1.5676373563350032"/>
          </div>
          <sub>
            <div>
              <const value="0.7848093286695563"/>
              <pi/>
            </div>
            <time/>
          </sub>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <div>
          <adf/>
          <const value="1.404744866081872"/>
        </div>
      </sin>
    </vertical>
  </genotype>
</population>
