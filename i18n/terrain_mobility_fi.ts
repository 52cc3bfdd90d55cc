<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fi_FI" sourcelanguage="en">
<context>
    <name>TerrainMobility</name>
    <message>
        <location filename="../provider.py" line="14"/>
        <source>Terrain mobility</source>
        <translation>Maastoliikkuvuus</translation>
    </message>
    <message>
        <location filename="../provider.py" line="17"/>
        <source>Terrain mobility: trafficability and off-road routing for forest machines</source>
        <translation>Maastoliikkuvuus: metsäkoneiden ajokelpoisuus ja maastoreititys</translation>
    </message>
    <message>
        <location filename="../algorithms/base.py" line="38"/>
        <source>Machine</source>
        <translation>Kone</translation>
    </message>
    <message>
        <location filename="../algorithms/base.py" line="39"/>
        <source>Terrain</source>
        <translation>Maasto</translation>
    </message>
    <message>
        <location filename="../algorithms/base.py" line="40"/>
        <source>Weather</source>
        <translation>Sää</translation>
    </message>
    <message>
        <location filename="../algorithms/base.py" line="41"/>
        <source>Routing</source>
        <translation>Reititys</translation>
    </message>
    <message>
        <location filename="../algorithms/base.py" line="42"/>
        <source>Workflow</source>
        <translation>Työnkulku</translation>
    </message>
    <message>
        <location filename="../algorithms/base.py" line="117"/>
        <source>The {0} layer could not be read.</source>
        <translation>Tasoa {0} ei voitu lukea.</translation>
    </message>
    <message>
        <location filename="../algorithms/base.py" line="120"/>
        <source>The {0} has no valid coordinate reference system.</source>
        <translation>Tasolla {0} ei ole kelvollista koordinaattijärjestelmää.</translation>
    </message>
    <message>
        <location filename="../algorithms/base.py" line="123"/>
        <source>The {0} is in a geographic CRS ({1}, degrees). Terrain Mobility needs metres: reproject it first to a projected CRS such as ETRS-TM35FIN (EPSG:3067) with Raster ▸ Projections ▸ Warp (Reproject).</source>
        <translation>Taso {0} on maantieteellisessä koordinaattijärjestelmässä ({1}, asteina). Maastoliikkuvuus tarvitsee metrit: projisoi taso ensin tasokoordinaatistoon, esimerkiksi ETRS-TM35FIN (EPSG:3067), valikosta Rasteri ▸ Projektiot ▸ Muunna (uudelleenprojisoi).</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="132"/>
        <source>cost surface,friction,resistance,trafficability,soil,snow,frost,ice,no-go,bearing capacity</source>
        <translation>kustannuspinta,kitka,kulkuvastus,ajokelpoisuus,maalaji,lumi,routa,jää,kulkueste,kantavuus,cost surface,friction,resistance,trafficability,soil,snow,frost,ice,no-go,bearing capacity</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="135"/>
        <source>Cost surface (horizontal resistance)</source>
        <translation>Kustannuspinta (vaakasuora kulkuvastus)</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="138"/>
        <source>&lt;p&gt;Computes the paper's cost surface of a cell (§7.1, horizontal factor (b)) for one machine: the direction-independent horizontal resistance &lt;b&gt;F_b = rolling + obstacle + snow&lt;/b&gt; (kN), the dimensionless &lt;b&gt;friction F_b / F_min&lt;/b&gt; (F_min = rolling on a paved road, 0.015·W) and the &lt;b&gt;no-go reason&lt;/b&gt; code of every cell (bit flags; 0 = passable; several limits add up). No-go cells are nodata in the resistance and friction rasters. Slope and lateral inclination depend on the direction of travel and are applied by the route algorithm.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Inputs&lt;/b&gt; are aligned to the DEM grid with GDAL (nearest for soil codes, bilinear for moisture/snow/frost/obstacles; other CRS are reprojected). The DEM must be in a projected CRS (metres) unless &lt;i&gt;Reproject a geographic DEM&lt;/i&gt; is ticked. Soil comes from a raster of soil codes or from polygons with a code field; codes must be in the soil table (soils.csv format). Each condition is a constant, or a raster that overrides it; empty moisture means the natural moisture of the soil table. Water polygons use the ice rules (§3.2.6) instead of the soil. Disadvantage polygons carry a coefficient of disadvantage (§3.1.3; a field or an expression that may use &lt;code&gt;@HOUR&lt;/code&gt; or &lt;code&gt;"HOUR"&lt;/code&gt;); an empty value or ≥ 1e9 means forbidden; outside the polygons it is 1; where polygons overlap the largest wins. Clearance polygons (gates, underpasses) hold the maximum passable width and height (m).&lt;/p&gt;&lt;p&gt;Optional diagnostics: rolling coefficient, sinkage and safe wheel load (band 1 front axle, band 2 rear axle), where tyre chains are needed, and the coefficient of disadvantage raster for the route algorithm's DISADVANTAGE input (forbidden = nodata).&lt;/p&gt;</source>
        <translation>&lt;p&gt;Laskee mallin kustannuspinnan solulle (§7.1, vaakatekijä (b)) yhdelle koneelle: suunnasta riippumattoman vaakasuoran kulkuvastuksen &lt;b&gt;F_b = vierintä + esteet + lumi&lt;/b&gt; (kN), dimensiottoman &lt;b&gt;kitkan F_b / F_min&lt;/b&gt; (F_min = vierintävastus päällystetyllä tiellä, 0,015·W) ja jokaisen solun &lt;b&gt;ajokelvottomuuden syykoodin&lt;/b&gt; (bittiliput; 0 = ajettava; useat rajat summautuvat). Ajokelvottomat solut ovat kulkuvastus- ja kitkarastereissa nodata-arvoisia. Kaltevuus ja sivukaltevuus riippuvat ajosuunnasta, ja ne ottaa huomioon reititysalgoritmi.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Syötteet&lt;/b&gt; sovitetaan korkeusmallin hilaan GDALilla (maalajikoodeille lähin naapuri, kosteudelle/lumelle/roudalle/esteille bilineaarinen; muut koordinaattijärjestelmät projisoidaan). Korkeusmallin on oltava tasokoordinaatistossa (metrit), ellei &lt;i&gt;Projisoi maantieteellinen korkeusmalli&lt;/i&gt; ole valittuna. Maalaji saadaan maalajikoodien rasterista tai polygoneista, joilla on koodikenttä; koodien on löydyttävä maalajitaulukosta (soils.csv-muoto). Jokainen olosuhde on vakio tai rasteri, joka korvaa vakion; tyhjä kosteus tarkoittaa maalajitaulukon luonnollista kosteutta. Vesialueilla käytetään maalajin sijaan jään kantavuuden sääntöjä (§3.2.6). Haittapolygoneilla on haittakerroin (§3.1.3; kenttä tai lauseke, jossa voi käyttää &lt;code&gt;@HOUR&lt;/code&gt; tai &lt;code&gt;"HOUR"&lt;/code&gt;); tyhjä arvo tai ≥ 1e9 tarkoittaa kiellettyä; polygonien ulkopuolella kerroin on 1; päällekkäisistä polygoneista suurin ratkaisee. Läpikulkupolygoneissa (portit, alikulut) on suurin sallittu leveys ja korkeus (m).&lt;/p&gt;&lt;p&gt;Valinnaiset diagnostiikkatasot: vierintävastuskerroin, uppouma ja turvallinen pyöräkuorma (kanava 1 etuakseli, kanava 2 taka-akseli), missä rengasketjut tarvitaan, sekä haittakerroinrasteri reititysalgoritmin DISADVANTAGE-syötteeksi (kielletty = nodata).&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="172"/>
        <location filename="../algorithms/standstoroad.py" line="214"/>
        <source>DEM (metres, projected CRS): defines the grid</source>
        <translation>Korkeusmalli (metrit, tasokoordinaatisto): määrää hilan</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="173"/>
        <source>Reproject a geographic DEM to UTM</source>
        <translation>Projisoi maantieteellinen korkeusmalli UTM-tasoon</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="175"/>
        <location filename="../algorithms/soil_params.py" line="48"/>
        <source>Soil code raster</source>
        <translation>Maalajikoodien rasteri</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="176"/>
        <location filename="../algorithms/soil_params.py" line="51"/>
        <source>Soil polygons (instead of the raster)</source>
        <translation>Maalajipolygonit (rasterin sijaan)</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="178"/>
        <location filename="../algorithms/soil_params.py" line="54"/>
        <source>Soil code field</source>
        <translation>Maalajikoodin kenttä</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="180"/>
        <location filename="../algorithms/soil_params.py" line="57"/>
        <source>Soil table (CSV, soils.csv format; default: shipped)</source>
        <translation>Maalajitaulukko (CSV, soils.csv-muoto; oletus: mukana tuleva)</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="186"/>
        <source>{0} raster [{1}] (overrides the value)</source>
        <translation>{0}, rasteri [{1}] (korvaa arvon)</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="188"/>
        <source>Snow density (eq 3.5 low: 35·h, eq 3.6 high: 60·h)</source>
        <translation>Lumen tiheys (kaava 3.5 pieni: 35·h, kaava 3.6 suuri: 60·h)</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="192"/>
        <source>Tyre chains fitted</source>
        <translation>Rengasketjut asennettu</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="193"/>
        <source>Water polygons (lakes, rivers): ice rules</source>
        <translation>Vesialueiden polygonit (järvet, joet): jään kantavuus</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="196"/>
        <source>Blue ice thickness [cm]</source>
        <translation>Teräsjään paksuus [cm]</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="197"/>
        <source>Snow ice thickness [cm]</source>
        <translation>Kohvajään paksuus [cm]</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="198"/>
        <source>Days with mean temperature above 0 °C</source>
        <translation>Päiviä, joiden keskilämpötila on yli 0 °C</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="199"/>
        <source>Air temperature [°C]</source>
        <translation>Ilman lämpötila [°C]</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="203"/>
        <source>Disadvantage / forbidden polygons</source>
        <translation>Haitta- / kieltoalueiden polygonit</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="206"/>
        <source>Coefficient of disadvantage (field or expression; may use @HOUR)</source>
        <translation>Haittakerroin (kenttä tai lauseke; voi käyttää muuttujaa @HOUR)</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="208"/>
        <source>Hour of the day (for the disadvantage expression)</source>
        <translation>Vuorokauden tunti (haittakerroinlausekkeelle)</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="211"/>
        <source>Clearance polygons (gates, underpasses)</source>
        <translation>Läpikulkurajoitusten polygonit (portit, alikulut)</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="213"/>
        <source>Maximum passable width field [m]</source>
        <translation>Suurimman sallitun leveyden kenttä [m]</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="216"/>
        <source>Maximum passable height field [m]</source>
        <translation>Suurimman sallitun korkeuden kenttä [m]</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="220"/>
        <source>Rows per processing block (empty: automatic)</source>
        <translation>Rivejä käsittelylohkossa (tyhjä: automaattinen)</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="222"/>
        <source>Horizontal resistance F_b [kN]</source>
        <translation>Vaakasuora kulkuvastus F_b [kN]</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="223"/>
        <source>Friction F_b / F_min</source>
        <translation>Kitka F_b / F_min</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="224"/>
        <source>No-go reason codes</source>
        <translation>Ajokelvottomuuden syykoodit</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="234"/>
        <location filename="../algorithms/soil_params.py" line="66"/>
        <source>Give exactly one soil input: SOIL (raster) or SOIL_VECTOR (polygons).</source>
        <translation>Anna täsmälleen yksi maalajisyöte: SOIL (rasteri) tai SOIL_VECTOR (polygonit).</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="236"/>
        <location filename="../algorithms/soil_params.py" line="68"/>
        <source>SOIL_FIELD: choose the numeric soil code field of SOIL_VECTOR.</source>
        <translation>SOIL_FIELD: valitse SOIL_VECTOR-tason numeerinen maalajikoodin kenttä.</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="241"/>
        <source>{0}: {1} must be between {2} and {3} {4}, got {5}.</source>
        <translation>{0}: arvon {1} on oltava välillä {2} … {3} {4}, annettu {5}.</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="246"/>
        <source>CLEARANCE: choose CLEARANCE_WIDTH_FIELD and/or CLEARANCE_HEIGHT_FIELD.</source>
        <translation>CLEARANCE: valitse CLEARANCE_WIDTH_FIELD ja/tai CLEARANCE_HEIGHT_FIELD.</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="260"/>
        <location filename="../algorithms/soil_params.py" line="82"/>
        <source>SOIL_TABLE: {0}</source>
        <translation>SOIL_TABLE: {0}</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="271"/>
        <location filename="../algorithms/soil_params.py" line="89"/>
        <location filename="../algorithms/standstoroad.py" line="281"/>
        <source>{0}: the raster layer could not be read.</source>
        <translation>{0}: rasteritasoa ei voitu lukea.</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="273"/>
        <location filename="../algorithms/soil_params.py" line="91"/>
        <location filename="../algorithms/standstoroad.py" line="283"/>
        <source>{0}: only file rasters (GDAL) are supported, not '{1}'.</source>
        <translation>{0}: vain tiedostorasterit (GDAL) ovat tuettuja, ei '{1}'.</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="283"/>
        <source>Reprojecting the geographic DEM to UTM (bilinear)…</source>
        <translation>Projisoidaan maantieteellinen korkeusmalli UTM-tasoon (bilineaarinen)…</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="290"/>
        <location filename="../algorithms/standstoroad.py" line="310"/>
        <source>DEM: {0}</source>
        <translation>Korkeusmalli: {0}</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="291"/>
        <source>Grid: {0} × {1} cells of {2:g} × {3:g} m.</source>
        <translation>Hila: {0} × {1} solua, solukoko {2:g} × {3:g} m.</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="330"/>
        <location filename="../algorithms/costsurface.py" line="358"/>
        <location filename="../algorithms/standstoroad.py" line="381"/>
        <source>Canceled: no output written.</source>
        <translation>Keskeytetty: tuloksia ei kirjoitettu.</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="361"/>
        <source>Soil code(s) not in the soil table {0}: {1}. Add them to a copy of soils.csv and give it as SOIL_TABLE.</source>
        <translation>Maalajikoodeja puuttuu maalajitaulukosta {0}: {1}. Lisää ne soils.csv-tiedoston kopioon ja anna se SOIL_TABLE-syötteenä.</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="370"/>
        <source>Reason {0} ({1}): {2} cells ({3:.1f} %)</source>
        <translation>Syy {0} ({1}): {2} solua ({3:.1f} %)</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="373"/>
        <source>F_min (paved road, 0.015·W) = {0:.2f} kN</source>
        <translation>F_min (päällystetty tie, 0,015·W) = {0:.2f} kN</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="375"/>
        <source>Resistance F_b (kN)</source>
        <translation>Kulkuvastus F_b (kN)</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="377"/>
        <source>Friction F_b/F_min</source>
        <translation>Kitka F_b/F_min</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="379"/>
        <source>No-go reasons</source>
        <translation>Ajokelvottomuuden syyt</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="403"/>
        <source>{0}: {1} must be between {2} and {3} {4}; the raster has values from {5:g} to {6:g} (set those cells to nodata or fix them).</source>
        <translation>{0}: arvon {1} on oltava välillä {2} … {3} {4}; rasterin arvot ovat välillä {5:g} … {6:g} (aseta virheelliset solut nodata-arvoon tai korjaa ne).</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="409"/>
        <source>{0}: the vector layer could not be read.</source>
        <translation>{0}: vektoritasoa ei voitu lukea.</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="411"/>
        <source>{0}: the vector layer has no features.</source>
        <translation>{0}: vektoritasolla ei ole kohteita.</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="422"/>
        <source>{0}: the vector layer has no valid CRS.</source>
        <translation>{0}: vektoritasolla ei ole kelvollista koordinaattijärjestelmää.</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="434"/>
        <source>{0}: no polygon with a usable value.</source>
        <translation>{0}: yhdelläkään polygonilla ei ole käyttökelpoista arvoa.</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="460"/>
        <location filename="../algorithms/soil_params.py" line="160"/>
        <source>SOIL_FIELD: SOIL_VECTOR has no field '{0}'.</source>
        <translation>SOIL_FIELD: SOIL_VECTOR-tasolla ei ole kenttää '{0}'.</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="474"/>
        <location filename="../algorithms/soil_params.py" line="174"/>
        <source>SOIL_FIELD: non-numeric soil codes: {0}</source>
        <translation>SOIL_FIELD: ei-numeerisia maalajikoodeja: {0}</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="484"/>
        <source>DISADVANTAGE without a coefficient: every polygon is forbidden.</source>
        <translation>DISADVANTAGE ilman haittakerrointa: jokainen polygoni on kielletty alue.</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="489"/>
        <source>DISADVANTAGE_FIELD: {0}</source>
        <translation>DISADVANTAGE_FIELD: {0}</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="531"/>
        <source>DISADVANTAGE_FIELD: the coefficient of disadvantage must be a number 0 … ∞ (empty = forbidden): {0}</source>
        <translation>DISADVANTAGE_FIELD: haittakertoimen on oltava luku 0 … ∞ (tyhjä = kielletty): {0}</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="542"/>
        <source>{0}: CLEARANCE has no field '{1}'.</source>
        <translation>{0}: CLEARANCE-tasolla ei ole kenttää '{1}'.</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="567"/>
        <source>CLEARANCE: non-numeric width/height: {0}</source>
        <translation>CLEARANCE: ei-numeerinen leveys/korkeus: {0}</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="569"/>
        <source>CLEARANCE: the machine ({0:g} m wide, {1:g} m high) fits every passage.</source>
        <translation>CLEARANCE: kone ({0:g} m leveä, {1:g} m korkea) mahtuu jokaisesta läpikulusta.</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="43"/>
        <source>Tractor's own (tare) mass M_T [kg]</source>
        <translation>Traktorin oma massa (tyhjäpaino) M_T [kg]</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="44"/>
        <source>Load mass M_L [kg] (load-bearing machines)</source>
        <translation>Kuorman massa M_L [kg] (kuormaa kantavat koneet)</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="45"/>
        <source>Bogie mass M_B [kg]</source>
        <translation>Telin massa M_B [kg]</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="47"/>
        <source>Wheels per axle (bogie) n_w</source>
        <translation>Pyöriä akselilla (telissä) n_w</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="49"/>
        <source>Tyre breadth b [m]</source>
        <translation>Renkaan leveys b [m]</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="51"/>
        <source>Tyre diameter d [m]</source>
        <translation>Renkaan halkaisija d [m]</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="56"/>
        <source>Tyre inflation pressure p_i [kPa]</source>
        <translation>Renkaan täyttöpaine p_i [kPa]</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="58"/>
        <source>Engine power (as rated) [kW]</source>
        <translation>Moottorin teho (nimellinen) [kW]</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="60"/>
        <source>Wheels on the rear bogie, if different</source>
        <translation>Pyöriä takatelissä, jos eri määrä</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="62"/>
        <source>Machine width w [m]</source>
        <translation>Koneen leveys w [m]</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="63"/>
        <source>Machine height h [m]</source>
        <translation>Koneen korkeus h [m]</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="64"/>
        <source>Machine length l [m]</source>
        <translation>Koneen pituus l [m]</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="65"/>
        <source>Ground clearance (highest obstacle) [m]</source>
        <translation>Maavara (korkein ylitettävä este) [m]</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="67"/>
        <source>Top speed off road [m/s]</source>
        <translation>Suurin nopeus maastossa [m/s]</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="82"/>
        <source>Machine preset</source>
        <translation>Konemalli</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="89"/>
        <source>Machine file (JSON, replaces the preset)</source>
        <translation>Konetiedosto (JSON, korvaa konemallin)</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="95"/>
        <source>Machine type</source>
        <translation>Konetyyppi</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="109"/>
        <source>Engine power norm (DIN ×0.55, SAE ×0.50)</source>
        <translation>Moottoritehon normi (DIN ×0,55, SAE ×0,50)</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="122"/>
        <source>&lt;h3&gt;Machine&lt;/h3&gt;&lt;p&gt;Pick a &lt;b&gt;preset&lt;/b&gt;, or a &lt;b&gt;machine file&lt;/b&gt; (JSON written by &lt;i&gt;Machine report&lt;/i&gt;), then override any value: masses in kg, tyre breadth and diameter in m, inflation pressure in kPa, engine power in kW (DIN or SAE rating). Values left empty come from the preset or file. Tyre, pressure and wheel values apply to both bogies. An unloaded machine (harvester) carries no load.&lt;/p&gt;&lt;p&gt;Presets:&lt;br&gt;{0}&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Kone&lt;/h3&gt;&lt;p&gt;Valitse &lt;b&gt;konemalli&lt;/b&gt; tai &lt;b&gt;konetiedosto&lt;/b&gt; (JSON, jonka &lt;i&gt;Koneraportti&lt;/i&gt; kirjoittaa) ja muuta tarvittaessa mitä tahansa arvoa: massat kg, renkaan leveys ja halkaisija m, täyttöpaine kPa, moottorin teho kW (DIN- tai SAE-teho). Tyhjiksi jätetyt arvot tulevat konemallista tai tiedostosta. Rengas-, paine- ja pyöräarvot koskevat molempia telejä. Kuormaamaton kone (hakkuukone) ei kanna kuormaa.&lt;/p&gt;&lt;p&gt;Konemallit:&lt;br&gt;{0}&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="143"/>
        <source>Machine preset '{0}' is unknown. Choose one of: {1}.</source>
        <translation>Konemallia '{0}' ei tunneta. Valitse jokin näistä: {1}.</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="151"/>
        <source>MACHINE_FILE: {0}</source>
        <translation>MACHINE_FILE: {0}</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="180"/>
        <location filename="../algorithms/soil_params.py" line="113"/>
        <location filename="../algorithms/standstoroad.py" line="292"/>
        <source>{0}: {1}</source>
        <translation>{0}: {1}</translation>
    </message>
    <message>
        <location filename="../algorithms/machinereport.py" line="25"/>
        <source>Wheel load, front bogie W_f</source>
        <translation>Pyöräkuorma, etuteli W_f</translation>
    </message>
    <message>
        <location filename="../algorithms/machinereport.py" line="26"/>
        <source>Wheel load, rear bogie W_r</source>
        <translation>Pyöräkuorma, takateli W_r</translation>
    </message>
    <message>
        <location filename="../algorithms/machinereport.py" line="27"/>
        <source>Total weight W</source>
        <translation>Kokonaispaino W</translation>
    </message>
    <message>
        <location filename="../algorithms/machinereport.py" line="28"/>
        <source>Maximum wheel load W_max</source>
        <translation>Suurin pyöräkuorma W_max</translation>
    </message>
    <message>
        <location filename="../algorithms/machinereport.py" line="29"/>
        <source>Usable net engine power P_net</source>
        <translation>Käytettävissä oleva nettoteho P_net</translation>
    </message>
    <message>
        <location filename="../algorithms/machinereport.py" line="31"/>
        <source>front</source>
        <translation>etuteli</translation>
    </message>
    <message>
        <location filename="../algorithms/machinereport.py" line="31"/>
        <source>rear</source>
        <translation>takateli</translation>
    </message>
    <message>
        <location filename="../algorithms/machinereport.py" line="33"/>
        <source>Tyre deflection δ, {0}</source>
        <translation>Renkaan painuma δ, {0}</translation>
    </message>
    <message>
        <location filename="../algorithms/machinereport.py" line="34"/>
        <source>Contact pressure q, {0}</source>
        <translation>Kosketuspaine q, {0}</translation>
    </message>
    <message>
        <location filename="../algorithms/machinereport.py" line="35"/>
        <source>Contact area, {0}</source>
        <translation>Kosketuspinta-ala, {0}</translation>
    </message>
    <message>
        <location filename="../algorithms/machinereport.py" line="36"/>
        <source>Contact length L, {0}</source>
        <translation>Kosketuspituus L, {0}</translation>
    </message>
    <message>
        <location filename="../algorithms/machinereport.py" line="37"/>
        <source>Equivalent contact radius r, {0}</source>
        <translation>Ekvivalentti kosketussäde r, {0}</translation>
    </message>
    <message>
        <location filename="../algorithms/machinereport.py" line="45"/>
        <source>forwarder,harvester,wheel load,tyre,contact pressure,deflection,engine power</source>
        <translation>kuormatraktori,hakkuukone,pyöräkuorma,rengas,kosketuspaine,painuma,moottorin teho,forwarder,harvester,wheel load,tyre,contact pressure,deflection,engine power</translation>
    </message>
    <message>
        <location filename="../algorithms/machinereport.py" line="48"/>
        <location filename="../algorithms/machinereport.py" line="65"/>
        <location filename="../algorithms/machinereport.py" line="121"/>
        <source>Machine report</source>
        <translation>Koneraportti</translation>
    </message>
    <message>
        <location filename="../algorithms/machinereport.py" line="51"/>
        <source>&lt;p&gt;Computes the paper's Machine object for a forest machine: wheel loads of the front and rear bogie (eq 2.1–2.4, kN), tyre deflection (2.5, m), contact pressure (2.6, kPa), contact area, length and equivalent radius (2.8–2.10) per bogie, the usable net engine power (§2.1.5, kW) and the largest resistance that still passes the 0.1 m/s power check (eq 2.11).&lt;/p&gt;&lt;p&gt;Outputs are numbers (usable in the graphical modeller and by &lt;code&gt;qgis_process --json&lt;/code&gt;), an HTML report, and optionally a machine JSON file that other algorithms accept as &lt;b&gt;Machine file&lt;/b&gt;.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Laskee mallin Kone-olion metsäkoneelle: etu- ja takatelin pyöräkuormat (kaavat 2.1–2.4, kN), renkaan painuman (2.5, m), kosketuspaineen (2.6, kPa), kosketuspinta-alan, -pituuden ja ekvivalentin kosketussäteen (2.8–2.10) teleittäin, käytettävissä olevan nettotehon (§2.1.5, kW) ja suurimman kulkuvastuksen, jolla 0,1 m/s:n tehoehto vielä täyttyy (kaava 2.11).&lt;/p&gt;&lt;p&gt;Tulokset ovat lukuja (käytettävissä graafisessa mallintajassa ja komennolla &lt;code&gt;qgis_process --json&lt;/code&gt;), HTML-raportti ja valinnaisesti koneen JSON-tiedosto, jonka muut algoritmit hyväksyvät &lt;b&gt;konetiedostona&lt;/b&gt;.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../algorithms/machinereport.py" line="65"/>
        <source>HTML files (*.html)</source>
        <translation>HTML-tiedostot (*.html)</translation>
    </message>
    <message>
        <location filename="../algorithms/machinereport.py" line="71"/>
        <source>Machine file (JSON)</source>
        <translation>Konetiedosto (JSON)</translation>
    </message>
    <message>
        <location filename="../algorithms/machinereport.py" line="71"/>
        <source>JSON files (*.json)</source>
        <translation>JSON-tiedostot (*.json)</translation>
    </message>
    <message>
        <location filename="../algorithms/machinereport.py" line="88"/>
        <source>Power check (eq 2.11): moves with total resistance above {0:.0f} kN are impossible.</source>
        <translation>Tehoehto (kaava 2.11): siirtymät, joiden kokonaisvastus ylittää {0:.0f} kN, ovat mahdottomia.</translation>
    </message>
    <message>
        <location filename="../algorithms/machinereport.py" line="123"/>
        <source>Quantity</source>
        <translation>Suure</translation>
    </message>
    <message>
        <location filename="../algorithms/machinereport.py" line="124"/>
        <source>Value</source>
        <translation>Arvo</translation>
    </message>
    <message>
        <location filename="../algorithms/machinereport.py" line="125"/>
        <source>Unit</source>
        <translation>Yksikkö</translation>
    </message>
    <message>
        <location filename="../algorithms/machinereport.py" line="126"/>
        <source>Equation</source>
        <translation>Kaava</translation>
    </message>
    <message>
        <location filename="../algorithms/machinereport.py" line="129"/>
        <source>Power check (eq 2.11): P_net / F_T ≥ 0.1 m/s holds for total resistance up to {0:.0f} kN.</source>
        <translation>Tehoehto (kaava 2.11): P_net / F_T ≥ 0,1 m/s täyttyy, kun kokonaisvastus on enintään {0:.0f} kN.</translation>
    </message>
    <message>
        <location filename="../algorithms/machinereport.py" line="132"/>
        <source>Machine inputs</source>
        <translation>Koneen lähtötiedot</translation>
    </message>
    <message>
        <location filename="../algorithms/soil_params.py" line="107"/>
        <source>SOIL: {0}</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/soil_params.py" line="116"/>
        <location filename="../algorithms/soil_params.py" line="156"/>
        <source>SOIL_VECTOR: the vector layer could not be read.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/soil_params.py" line="119"/>
        <source>SOIL_VECTOR: the vector layer has no valid CRS.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/soil_params.py" line="121"/>
        <source>SOIL_VECTOR is in a geographic CRS ({0}, degrees): reproject it to a projected CRS (metres) or give a grid raster.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/soil_params.py" line="124"/>
        <source>CELL_SIZE must be &gt; 0 m, got {0}.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/soil_params.py" line="127"/>
        <source>SOIL_VECTOR: the vector layer has no features.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/soil_params.py" line="176"/>
        <source>SOIL_VECTOR: no polygon with a soil code.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="168"/>
        <source>stands,forwarding,forwarding distance,landing,roadside,road,forest,haulage,route,least cost</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="171"/>
        <source>Stands to road (forwarding routes and landings)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="174"/>
        <source>&lt;p&gt;For every tree stand (§4) the cheapest off-road route of the machine from the stand's haulage centre to the nearest reachable road cell (§5), on the cost surface of §7: moves priced by the route model of &lt;i&gt;Optimal route&lt;/i&gt; (slope resistance of table 3.1 in the direction of travel, F_b of the cells, lateral-inclination and power go/no-go per move).&lt;/p&gt;&lt;p&gt;One multi-source search runs from all road cells on the reversed graph, so each stand's cost is exact for travel &lt;b&gt;from the stand to the road&lt;/b&gt;, and the run time hardly grows with the number of stands.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Inputs&lt;/b&gt;: stand polygons (optional id field and volume/weight field), road lines with an optional filter expression for the roads that can take a landing (e.g. &lt;code&gt;"road_class" &amp;gt;= 5&lt;/code&gt;), the DEM (projected CRS), the RESISTANCE raster of &lt;i&gt;Cost surface&lt;/i&gt; (F_b, kN; nodata = no-go) and optionally its coefficient of disadvantage raster and its reason raster (to say why a stand's centre is no-go). The graphical-modeller model &lt;i&gt;Stands to road with season&lt;/i&gt; chains frost depth → cost surface → this algorithm.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Haulage centre&lt;/b&gt;: the polygon centroid (may fall outside a concave stand), a point guaranteed on the polygon, or the mean of the stand's cells weighted by the VOLUME_RASTER (m³/ha) — by cell area, i.e. the mean of the cell centres, when no volume raster is given.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Outputs&lt;/b&gt;: routes (one line per reachable stand, with the attributes of &lt;i&gt;Optimal route&lt;/i&gt;), the stands with forwarding distance (horizontal route length, m), surface distance, cost, energy, time, reachable yes/no and the reason, and the landings (one point per road cell that receives stands, with the number of stands, their ids, their summed weight and the road's attributes). Invalid geometries are repaired; multipart stands are one stand.&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="202"/>
        <source>Tree stands (polygons)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="204"/>
        <source>Stand id field (empty: feature id)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="207"/>
        <source>Volume / weight field (e.g. m³), summed per landing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="210"/>
        <source>Roads (lines)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="212"/>
        <source>Roads that can take a landing (filter expression; empty: all)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="216"/>
        <source>Horizontal resistance F_b [kN] (Cost surface output; nodata = no-go)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="218"/>
        <source>Coefficient of disadvantage raster (Cost surface output; nodata = forbidden)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="220"/>
        <source>No-go reason raster (Cost surface output, for messages)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="225"/>
        <source>Growing stock raster [m³/ha] (for the volume-weighted centre)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="226"/>
        <source>Haulage centre of a stand</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="230"/>
        <source>Moves: 8 neighbours or 16 (with knight moves)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="234"/>
        <source>Cost to minimise: energy (kJ) or time (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="239"/>
        <source>Lateral inclination limit [°] (§3.1.1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="243"/>
        <location filename="../algorithms/standstoroad.py" line="689"/>
        <source>Forwarding routes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="245"/>
        <source>Stands with forwarding distance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="247"/>
        <location filename="../algorithms/standstoroad.py" line="691"/>
        <source>Landings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="248"/>
        <source>Number of stands</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="249"/>
        <source>Number of stands with a route</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="251"/>
        <source>Mean forwarding distance of the reachable stands [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="252"/>
        <source>Mean one-way driving time [s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="254"/>
        <source>Weight-weighted mean forwarding distance [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="264"/>
        <source>ROAD_FILTER: {0}</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="338"/>
        <source>{0} road cells on the DEM grid, {1} of them passable (landing candidates).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="358"/>
        <source>haulage centre outside the DEM</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="364"/>
        <source>haulage centre {0}</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="369"/>
        <source>no road cell within the DEM</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="370"/>
        <source>every road cell is no-go in the cost surface</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="376"/>
        <source>Accumulating the cost to the roads from {0} road cells ({1} neighbours, {2})…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="389"/>
        <source>no passable route to any road: the stand is cut off by no-go terrain</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="417"/>
        <source>{0} of {1} stands reach a road; mean forwarding distance {2:.0f} m; {3} landings.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="421"/>
        <source>Stand {0}: not reachable — {1}</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="429"/>
        <source>ROADS: the vector layer could not be read.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="431"/>
        <source>ROADS: the vector layer has no valid CRS.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="451"/>
        <source>ROADS: feature {0} cannot be reprojected to the DEM CRS: {1}</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="455"/>
        <source>ROADS: the filter {0} selects no road (of {1} features). Loosen the expression.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="457"/>
        <source>ROADS: the layer has no road lines.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="477"/>
        <location filename="../algorithms/standstoroad.py" line="480"/>
        <source>ROADS: no road lies within the DEM (check the layers' extents and CRS).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="487"/>
        <source>STANDS: the vector layer could not be read.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="489"/>
        <source>STANDS: the vector layer has no valid CRS.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="496"/>
        <source>STAND_ID_FIELD: STANDS has no field '{0}'.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="501"/>
        <source>WEIGHT_FIELD: STANDS has no field '{0}'.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="517"/>
        <source>the stand has no geometry</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="524"/>
        <source>cannot reproject the stand to the DEM CRS: {0}</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="532"/>
        <source>invalid geometry that cannot be repaired</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="535"/>
        <source>Stand {0}: invalid geometry repaired (makeValid).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="540"/>
        <source>STANDS: the layer has no features.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="584"/>
        <source>CENTRE volume_weighted without VOLUME_RASTER: the cells are weighted by area.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="592"/>
        <source>Stand {0}: no weighted cell centre inside; using a point on its surface.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="687"/>
        <source>Stands (forwarding distance)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../algorithms/styling.py" line="93"/>
        <source>several limits: {0}</source>
        <translation>useita rajoja: {0}</translation>
    </message>
    <message>
        <location filename="../algorithms/styling.py" line="111"/>
        <source>no chains needed</source>
        <translation>ketjuja ei tarvita</translation>
    </message>
    <message>
        <location filename="../algorithms/styling.py" line="112"/>
        <source>tyre chains needed</source>
        <translation>rengasketjut tarvitaan</translation>
    </message>
    <message>
        <location filename="../model/reasons.py" line="21"/>
        <source>passable</source>
        <translation>ajettava</translation>
    </message>
    <message>
        <location filename="../model/reasons.py" line="22"/>
        <source>no data</source>
        <translation>ei tietoa</translation>
    </message>
    <message>
        <location filename="../model/reasons.py" line="23"/>
        <source>soil bearing capacity exceeded</source>
        <translation>maan kantavuus ylittyy</translation>
    </message>
    <message>
        <location filename="../model/reasons.py" line="24"/>
        <source>snow too deep</source>
        <translation>liian syvä lumi</translation>
    </message>
    <message>
        <location filename="../model/reasons.py" line="25"/>
        <source>obstacle too high</source>
        <translation>liian korkea este</translation>
    </message>
    <message>
        <location filename="../model/reasons.py" line="26"/>
        <source>engine power insufficient</source>
        <translation>moottorin teho ei riitä</translation>
    </message>
    <message>
        <location filename="../model/reasons.py" line="27"/>
        <source>forbidden area</source>
        <translation>kielletty alue</translation>
    </message>
    <message>
        <location filename="../model/reasons.py" line="28"/>
        <source>ice too weak or open water</source>
        <translation>jää ei kanna tai avovettä</translation>
    </message>
    <message>
        <location filename="../model/reasons.py" line="29"/>
        <source>sinkage beyond wheel geometry</source>
        <translation>uppouma ylittää pyörän mitat</translation>
    </message>
    <message>
        <location filename="../model/reasons.py" line="30"/>
        <source>machine too wide or high for passage</source>
        <translation>kone liian leveä tai korkea läpikulkuun</translation>
    </message>
</context>
</TS>
