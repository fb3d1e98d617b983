<population size="6">
  <genotype version="1" fitness="61.885890540742786" gait="rolling">
    <horizontal>
      <mul>
        <cos>
          <mul>
            <const value="1.1061965940414746"/>
            <const value="0.3224923524167631"/>
          </mul>
        </cos>
        <cos>
          <add>
            <div>
              <segment/>
              <const value="1.8067916485164015"/>
            </div>
            <mul>
              <pi/>
              <time/>
            </mul>
          </add>
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="0.23789544916434324" range="0.4984498426293952" threshold="0.24031347651277604"/>
  </genotype>
  <genotype version="1" fitness="61.885890540742786" gait="rolling">
    <horizontal>
      <mul>
        <cos>
          <mul>
            <const value="1.1061965940414746"/>
            <const value="0.3224923524167631"/>
          </mul>
        </cos>
        <cos>
          <add>
            <div>
              <segment/>
              <const value="1.8067916485164015"/>
            </div>
            <mul>
              <pi/>
              <time/>
            </mul>
          </add>
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="0.23789544916434324" range="0.4984498426293952" threshold="0.5276104346270183"/>
  </genotype>
  <genotype version="1" fitness="61.885890540742786" gait="rolling">
    <horizontal>
      <mul>
        <cos>
          <mul>
            <const value="1.1061965940414746"/>
            <const value="0.3224923524167631"/>
          </mul>
        </cos>
        <cos>
          <add>
            <div>
              <segment/>
              <const value="1.8067916485164015"/>
            </div>
            <mul>
              <pi/>
              <time/>
            </mul>
          </add>
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="0.23789544916434324" range="1.7821090940221633" threshold="0.03956295996937364"/>
  </genotype>
  <genotype version="1" fitness="61.885890540742786" gait="rolling">
    <horizontal>
      <mul>
        <cos>
          <mul>
            <const value="1.1061965940414746"/>
            <const value="0.3224923524167631"/>
          </mul>
        </cos>
        <cos>
          <add>
            <div>
              <segment/>
              <const value="1.8067916485164015"/>
            </div>
            <mul>
              <pi/>
              <time/>
            </mul>
          </add>
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="0.23789544916434324" range="0.4984498426293952" threshold="0.5822537829598808"/>
  </genotype>
  <genotype version="1" fitness="61.885890540742786" gait="rolling">
    <horizontal>
      <mul>
        <cos>
          <mul>
            <const value="1.1061965940414746"/>
            <const value="0.3224923524167631"/>
          </mul>
        </cos>
        <cos>
          <add>
            <div>
              <segment/>
              <const value="1.8067916485164015"/>
            </div>
            <mul>
              <pi/>
              <time/>
            </mul>
          </add>
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="1.2187062469468972" range="0.4984498426293952" threshold="0.22789816910876323"/>
  </genotype>
  <genotype version="1" fitness="61.885890540742786" gait="rolling">
    <horizontal>
      <mul>
        <cos>
          <mul>
            <const value="1.1061965940414746"/>
            <const value="0.3224923524167631"/>
          </mul>
        </cos>
        <cos>
          <add>
            <div>
              <segment/>
              <const value="1.8067916485164015"/>
            </div>
            <mul>
              <pi/>
              <time/>
            </mul>
          </add>
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="0.6335952340594302" range="0.4984498426293952" threshold="0.5276104346270183"/>
  </genotype>
</population>
