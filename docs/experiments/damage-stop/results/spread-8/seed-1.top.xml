<population size="6">
  <genotype version="1" fitness="131.6217295160316" gait="rolling">
    <horizontal>
      <mul>
        <sin>
          <div>
            <add>
              <mul>
                <time/>
                <pi/>
              </mul>
              <div>
                <time/>
                <const value="0.7913971611576569"/>
              </div>
            </add>
            <sin>
              <cos>
                <const value="0.325984056358829"/>
              </cos>
            </sin>
          </div>
        </sin>
        <sin>
          <cos>
            <const value="0.9850604941661578"/>
          </cos>
        </sin>
      </mul>
    </horizontal>
    <vertical>
      <add>
        <const value="1.2327675821898205"/>
        <sub>
          <sub>
            <segment/>
            <div>
              <segment/>
              <adf/>
            </div>
          </sub>
          <const value="1.9374969929872803"/>
        </sub>
      </add>
    </vertical>
  </genotype>
  <genotype version="1" fitness="115.6603103814666" gait="rolling">
    <horizontal>
      <mul>
        <sin>
          <div>
            <add>
              <mul>
                <time/>
                <const value="1.7996308579690568"/>
              </mul>
              <div>
                <time/>
                <const value="0.9680712696449953"/>
              </div>
            </add>
            <sin>
              <cos>
                <const value="0.9850604941661578"/>
              </cos>
            </sin>
          </div>
        </sin>
        <sin>
          <cos>
            <const value="0.9850604941661578"/>
          </cos>
        </sin>
      </mul>
    </horizontal>
    <vertical>
      <add>
        <const value="1.2327675821898205"/>
        <sub>
          <sub>
            <segment/>
            <div>
              <segment/>
              <adf/>
            </div>
          </sub>
          <const value="1.9374969929872803"/>
        </sub>
      </add>
    </vertical>
  </genotype>
  <genotype version="1" fitness="101.53281342251152" gait="rolling">
    <horizontal>
      <mul>
        <sin>
          <div>
            <add>
              <mul>
                <time/>
                <pi/>
              </mul>
              <div>
                <time/>
                <const value="0.7913971611576569"/>
              </div>
            </add>
            <sin>
              <cos>
                <const value="0.325984056358829"/>
              </cos>
            </sin>
          </div>
        </sin>
        <sin>
          <cos>
            <const value="0.9850604941661578"/>
          </cos>
        </sin>
      </mul>
    </horizontal>
    <vertical>
      <add>
        <const value="1.2327675821898205"/>
        <sub>
          <sub>
            <segment/>
            <div>
              <segment/>
              <adf/>
            </div>
          </sub>
          <const value="1.2327675821898205"/>
        </sub>
      </add>
    </vertical>
  </genotype>
  <genotype version="1" fitness="101.31132547814985" gait="rolling">
    <horizontal>
      <mul>
        <sin>
          <div>
            <add>
              <mul>
                <time/>
                <const value="0.9850604941661578"/>
              </mul>
              <div>
                <time/>
                <const value="0.7913971611576569"/>
              </div>
            </add>
            <sin>
              <cos>
                <const value="0.9850604941661578"/>
              </cos>
            </sin>
          </div>
        </sin>
        <sin>
          <cos>
            <const value="0.9850604941661578"/>
          </cos>
        </sin>
      </mul>
    </horizontal>
    <vertical>
      <add>
        <const value="1.2327675821898205"/>
        <sub>
          <sub>
            <segment/>
            <div>
              <segment/>
              <adf/>
            </div>
          </sub>
          <const value="1.9374969929872803"/>
        </sub>
      </add>
    </vertical>
  </genotype>
  <genotype version="1" fitness="85.01610646294043" gait="rolling">
    <horizontal>
      <mul>
        <sin>
          <div>
            <add>
              <mul>
                <time/>
                <const value="0.9850604941661578"/>
              </mul>
              <div>
                <time/>
                <const value="0.9680712696449953"/>
              </div>
            </add>
            <sin>
              <cos>
                <const value="0.9850604941661578"/>
              </cos>
            </sin>
          </div>
        </sin>
        <sin>
          <cos>
            <sin>
              <pi/>
            </sin>
          </cos>
        </sin>
      </mul>
    </horizontal>
    <vertical>
      <add>
        <const value="1.2327675821898205"/>
        <sub>
          <sub>
            <segment/>
            <div>
              <segment/>
              <adf/>
            </div>
          </sub>
          <const value="1.9374969929872803"/>
        </sub>
      </add>
    </vertical>
  </genotype>
  <genotype version="1" fitness="78.8943411606474" gait="rolling">
    <horizontal>
      <mul>
        <sin>
          <div>
            <add>
              <mul>
                <time/>
                <add>
                  <cos>
                    <const value="0.9680712696449953"/>
                  </cos>
                  <const value="1.8086015025729192"/>
                </add>
              </mul>
              <div>
                <time/>
                <const value="1.8086015025729192"/>
              </div>
            </add>
            <sin>
              <cos>
                <const value="0.325984056358829"/>
              </cos>
            </sin>
          </div>
        </sin>
        <sin>
          <cos>
            <const value="0.9850604941661578"/>
          </cos>
        </sin>
      </mul>
    </horizontal>
    <vertical>
      <add>
        <const value="1.2327675821898205"/>
        <sub>
          <sub>
            <segment/>
            <div>
              <segment/>
              <adf/>
            </div>
          </sub>
          <const value="1.9374969929872803"/>
        </sub>
      </add>
    </vertical>
  </genotype>
</population>
