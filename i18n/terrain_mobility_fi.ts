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
        <location filename="../algorithms/base.py" line="52"/>
        <source>Machine</source>
        <translation>Kone</translation>
    </message>
    <message>
        <location filename="../algorithms/base.py" line="53"/>
        <source>Terrain</source>
        <translation>Maasto</translation>
    </message>
    <message>
        <location filename="../algorithms/base.py" line="54"/>
        <source>Weather</source>
        <translation>Sää</translation>
    </message>
    <message>
        <location filename="../algorithms/base.py" line="55"/>
        <source>Routing</source>
        <translation>Reititys</translation>
    </message>
    <message>
        <location filename="../algorithms/base.py" line="56"/>
        <source>Workflow</source>
        <translation>Työnkulku</translation>
    </message>
    <message>
        <location filename="../algorithms/base.py" line="158"/>
        <source> Use a decimal point, not a comma.</source>
        <translation> Käytä desimaalipistettä, ei pilkkua.</translation>
    </message>
    <message>
        <location filename="../algorithms/base.py" line="159"/>
        <source>{0}: '{1}' is not a number.</source>
        <translation>{0}: '{1}' ei ole luku.</translation>
    </message>
    <message>
        <location filename="../algorithms/base.py" line="167"/>
        <source>{0}: {1} is not a finite number.</source>
        <translation>{0}: {1} ei ole äärellinen luku.</translation>
    </message>
    <message>
        <location filename="../algorithms/base.py" line="170"/>
        <source>≥ {0:g}</source>
        <translation>≥ {0:g}</translation>
    </message>
    <message>
        <location filename="../algorithms/base.py" line="172"/>
        <source>≤ {0:g}</source>
        <translation>≤ {0:g}</translation>
    </message>
    <message>
        <location filename="../algorithms/base.py" line="174"/>
        <source>{0:g} … {1:g}</source>
        <translation>{0:g} … {1:g}</translation>
    </message>
    <message>
        <location filename="../algorithms/base.py" line="175"/>
        <source>{0}: {1:g} is outside the accepted range ({2}).</source>
        <translation>{0}: {1:g} on sallitun välin ({2}) ulkopuolella.</translation>
    </message>
    <message>
        <location filename="../algorithms/base.py" line="178"/>
        <source>{0}: {1:g} is not a whole number.</source>
        <translation>{0}: {1:g} ei ole kokonaisluku.</translation>
    </message>
    <message>
        <location filename="../algorithms/base.py" line="181"/>
        <source>{0}: '{1}' is not one of the choices: {2}.</source>
        <translation>{0}: '{1}' ei ole mikään vaihtoehdoista: {2}.</translation>
    </message>
    <message>
        <location filename="../algorithms/base.py" line="267"/>
        <source>{0}: the raster layer could not be read.</source>
        <translation>{0}: rasteritasoa ei voitu lukea.</translation>
    </message>
    <message>
        <location filename="../algorithms/base.py" line="269"/>
        <source>{0}: only file rasters (GDAL) are supported, not '{1}'.</source>
        <translation>{0}: vain tiedostorasterit (GDAL) ovat tuettuja, ei '{1}'.</translation>
    </message>
    <message>
        <location filename="../algorithms/base.py" line="284"/>
        <source>The {0} layer could not be read.</source>
        <translation>Tasoa {0} ei voitu lukea.</translation>
    </message>
    <message>
        <location filename="../algorithms/base.py" line="287"/>
        <source>The {0} has no valid coordinate reference system.</source>
        <translation>Tasolla {0} ei ole kelvollista koordinaattijärjestelmää.</translation>
    </message>
    <message>
        <location filename="../algorithms/base.py" line="290"/>
        <source>The {0} is in a geographic CRS ({1}, degrees). Terrain Mobility needs metres: reproject it first to a projected CRS such as ETRS-TM35FIN (EPSG:3067) with Raster ▸ Projections ▸ Warp (Reproject).</source>
        <translation>Taso {0} on maantieteellisessä koordinaattijärjestelmässä ({1}, asteina). Maastoliikkuvuus tarvitsee metrit: projisoi taso ensin tasokoordinaatistoon, esimerkiksi ETRS-TM35FIN (EPSG:3067), valikosta Rasteri ▸ Projektiot ▸ Muunna (uudelleenprojisoi).</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="114"/>
        <source>cost surface,friction,resistance,trafficability,soil,snow,frost,ice,no-go,bearing capacity</source>
        <translation>kustannuspinta,kitka,kulkuvastus,ajokelpoisuus,maalaji,lumi,routa,jää,kulkueste,kantavuus,cost surface,friction,resistance,trafficability,soil,snow,frost,ice,no-go,bearing capacity</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="124"/>
        <source>Cost surface (horizontal resistance)</source>
        <translation>Kustannuspinta (vaakasuora kulkuvastus)</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="155"/>
        <location filename="../algorithms/trafficabilityrisk.py" line="163"/>
        <source>Reading the DEM grid</source>
        <translation>Korkeusmallin hilan luku</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="157"/>
        <location filename="../algorithms/trafficabilityrisk.py" line="165"/>
        <source>Aligning the inputs to the DEM grid</source>
        <translation>Syötteiden sovitus korkeusmallin hilaan</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="159"/>
        <source>Evaluating the cost surface block by block</source>
        <translation>Kustannuspinnan laskenta lohko kerrallaan</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="176"/>
        <location filename="../algorithms/standstoroad.py" line="162"/>
        <location filename="../algorithms/trafficabilityrisk.py" line="205"/>
        <source>DASK_SCHEDULER: {0}</source>
        <translation>DASK_SCHEDULER: {0}</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="180"/>
        <location filename="../algorithms/trafficabilityrisk.py" line="209"/>
        <source>{0}: {1} must be between {2} and {3} {4}.</source>
        <translation>{0}: arvon {1} on oltava välillä {2} … {3} {4}.</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="196"/>
        <source>Reason {0} ({1}): {2} cells ({3:.1f} %)</source>
        <translation>Syy {0} ({1}): {2} solua ({3:.1f} %)</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="199"/>
        <source>F_min (paved road, 0.015·W) = {0:.2f} kN</source>
        <translation>F_min (päällystetty tie, 0,015·W) = {0:.2f} kN</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface.py" line="214"/>
        <source>{0} covers {1:.1f} % of the DEM cells with heights; the other {2} cell(s) are nodata (reason 1).</source>
        <translation>{0} kattaa {1:.1f} % korkeusmallin soluista, joilla on korkeus; muut {2} solua ovat vailla arvoa (syy 1).</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface_inputs.py" line="65"/>
        <source>Reprojecting the geographic DEM to UTM (bilinear)…</source>
        <translation>Projisoidaan maantieteellinen korkeusmalli UTM-tasoon (bilineaarinen)…</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface_inputs.py" line="72"/>
        <location filename="../algorithms/route_common.py" line="166"/>
        <location filename="../algorithms/route_common.py" line="182"/>
        <source>DEM: {0}</source>
        <translation>Korkeusmalli: {0}</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface_inputs.py" line="73"/>
        <location filename="../algorithms/frostdepth.py" line="302"/>
        <source>Grid: {0} × {1} cells of {2:g} × {3:g} m.</source>
        <translation>Hila: {0} × {1} solua, solukoko {2:g} × {3:g} m.</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface_inputs.py" line="131"/>
        <source>{0}: {1} must be between {2} and {3} {4}; the raster has values from {5:g} to {6:g} (set those cells to nodata or fix them).</source>
        <translation>{0}: arvon {1} on oltava välillä {2} … {3} {4}; rasterin arvot ovat välillä {5:g} … {6:g} (aseta virheelliset solut nodata-arvoon tai korjaa ne).</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface_inputs.py" line="148"/>
        <source>DISADVANTAGE without a coefficient: every polygon is forbidden.</source>
        <translation>DISADVANTAGE ilman haittakerrointa: jokainen polygoni on kielletty alue.</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface_inputs.py" line="153"/>
        <source>DISADVANTAGE_FIELD: {0}</source>
        <translation>DISADVANTAGE_FIELD: {0}</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface_inputs.py" line="195"/>
        <source>DISADVANTAGE_FIELD: the coefficient of disadvantage must be a number 0 … ∞ (empty = forbidden): {0}</source>
        <translation>DISADVANTAGE_FIELD: haittakertoimen on oltava luku 0 … ∞ (tyhjä = kielletty): {0}</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface_inputs.py" line="206"/>
        <source>{0}: CLEARANCE has no field '{1}'.</source>
        <translation>{0}: CLEARANCE-tasolla ei ole kenttää '{1}'.</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface_inputs.py" line="231"/>
        <source>CLEARANCE: non-numeric width/height: {0}</source>
        <translation>CLEARANCE: ei-numeerinen leveys/korkeus: {0}</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface_inputs.py" line="233"/>
        <source>CLEARANCE: the machine ({0:g} m wide, {1:g} m high) fits every passage.</source>
        <translation>CLEARANCE: kone ({0:g} m leveä, {1:g} m korkea) mahtuu jokaisesta läpikulusta.</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface_params.py" line="75"/>
        <source>Rolling resistance coefficient μ_R (band 1 front, 2 rear)</source>
        <translation>Vierintävastuskerroin μ_R (kanava 1 etu, 2 taka)</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface_params.py" line="77"/>
        <source>Sinkage z [m] (band 1 front, 2 rear)</source>
        <translation>Uppouma z [m] (kanava 1 etu, 2 taka)</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface_params.py" line="79"/>
        <source>Safe wheel load W_imax [kN] (band 1 front, 2 rear)</source>
        <translation>Turvallinen pyöräkuorma W_imax [kN] (kanava 1 etu, 2 taka)</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface_params.py" line="81"/>
        <source>Tyre chains needed (1 = yes)</source>
        <translation>Rengasketjut tarvitaan (1 = kyllä)</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface_params.py" line="82"/>
        <source>Coefficient of disadvantage (input of the route's DISADVANTAGE)</source>
        <translation>Haittakerroin (reitin DISADVANTAGE-syöte)</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface_params.py" line="84"/>
        <source>Force components of F_b [kN] (bands rolling_kn, obstacle_kn, snow_kn)</source>
        <translation>F_b:n voimakomponentit [kN] (kanavat rolling_kn, obstacle_kn, snow_kn)</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface_params.py" line="95"/>
        <source>Horizontal resistance F_b [kN]</source>
        <translation>Vaakasuora kulkuvastus F_b [kN]</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface_params.py" line="96"/>
        <source>Resistance F_b (kN)</source>
        <translation>Kulkuvastus F_b (kN)</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface_params.py" line="97"/>
        <source>Friction F_b / F_min</source>
        <translation>Kitka F_b / F_min</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface_params.py" line="98"/>
        <source>Friction F_b/F_min</source>
        <translation>Kitka F_b/F_min</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface_params.py" line="99"/>
        <source>No-go reason codes</source>
        <translation>Ajokelvottomuuden syykoodit</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface_params.py" line="100"/>
        <source>No-go reasons</source>
        <translation>Ajokelvottomuuden syyt</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface_params.py" line="111"/>
        <source>&lt;p&gt;Computes the paper's cost surface of a cell (§7.1, horizontal factor (b)) for one machine: the direction-independent horizontal resistance &lt;b&gt;F_b = rolling + obstacle + snow&lt;/b&gt; (kN), the dimensionless &lt;b&gt;friction F_b / F_min&lt;/b&gt; (F_min = rolling on a paved road, 0.015·W) and the &lt;b&gt;no-go reason&lt;/b&gt; code of every cell (bit flags; 0 = passable; several limits add up). No-go cells are nodata in the resistance and friction rasters. Slope and lateral inclination depend on the direction of travel and are applied by the route algorithm.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Inputs&lt;/b&gt; are aligned to the DEM grid with GDAL (nearest for soil codes, bilinear for moisture/snow/frost/obstacles; other CRS are reprojected). The DEM must be in a projected CRS (metres) unless &lt;i&gt;Reproject a geographic DEM&lt;/i&gt; is ticked. Soil comes from a raster of soil codes or from polygons with a code field; codes must be in the soil table (soils.csv format). Each condition is a constant, or a raster that overrides it; empty moisture means the natural moisture of the soil table. Water polygons use the ice rules (§3.2.6) instead of the soil. Disadvantage polygons carry a coefficient of disadvantage (§3.1.3; a field or an expression that may use &lt;code&gt;@HOUR&lt;/code&gt; or &lt;code&gt;"HOUR"&lt;/code&gt;); an empty value or ≥ 1e9 means forbidden; outside the polygons it is 1; where polygons overlap the largest wins. Clearance polygons (gates, underpasses) hold the maximum passable width and height (m).&lt;/p&gt;&lt;p&gt;Optional diagnostics: rolling coefficient, sinkage and safe wheel load (band 1 front axle, band 2 rear axle), where tyre chains are needed, and the coefficient of disadvantage raster for the route algorithm's DISADVANTAGE input (forbidden = nodata).&lt;/p&gt;</source>
        <translation>&lt;p&gt;Laskee mallin kustannuspinnan solulle (§7.1, vaakatekijä (b)) yhdelle koneelle: suunnasta riippumattoman vaakasuoran kulkuvastuksen &lt;b&gt;F_b = vierintä + esteet + lumi&lt;/b&gt; (kN), dimensiottoman &lt;b&gt;kitkan F_b / F_min&lt;/b&gt; (F_min = vierintävastus päällystetyllä tiellä, 0,015·W) ja jokaisen solun &lt;b&gt;ajokelvottomuuden syykoodin&lt;/b&gt; (bittiliput; 0 = ajettava; useat rajat summautuvat). Ajokelvottomat solut ovat kulkuvastus- ja kitkarastereissa nodata-arvoisia. Kaltevuus ja sivukaltevuus riippuvat ajosuunnasta, ja ne ottaa huomioon reititysalgoritmi.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Syötteet&lt;/b&gt; sovitetaan korkeusmallin hilaan GDALilla (maalajikoodeille lähin naapuri, kosteudelle/lumelle/roudalle/esteille bilineaarinen; muut koordinaattijärjestelmät projisoidaan). Korkeusmallin on oltava tasokoordinaatistossa (metrit), ellei &lt;i&gt;Projisoi maantieteellinen korkeusmalli&lt;/i&gt; ole valittuna. Maalaji saadaan maalajikoodien rasterista tai polygoneista, joilla on koodikenttä; koodien on löydyttävä maalajitaulukosta (soils.csv-muoto). Jokainen olosuhde on vakio tai rasteri, joka korvaa vakion; tyhjä kosteus tarkoittaa maalajitaulukon luonnollista kosteutta. Vesialueilla käytetään maalajin sijaan jään kantavuuden sääntöjä (§3.2.6). Haittapolygoneilla on haittakerroin (§3.1.3; kenttä tai lauseke, jossa voi käyttää &lt;code&gt;@HOUR&lt;/code&gt; tai &lt;code&gt;"HOUR"&lt;/code&gt;); tyhjä arvo tai ≥ 1e9 tarkoittaa kiellettyä; polygonien ulkopuolella kerroin on 1; päällekkäisistä polygoneista suurin ratkaisee. Läpikulkupolygoneissa (portit, alikulut) on suurin sallittu leveys ja korkeus (m).&lt;/p&gt;&lt;p&gt;Valinnaiset diagnostiikkatasot: vierintävastuskerroin, uppouma ja turvallinen pyöräkuorma (kanava 1 etuakseli, kanava 2 taka-akseli), missä rengasketjut tarvitaan, sekä haittakerroinrasteri reititysalgoritmin DISADVANTAGE-syötteeksi (kielletty = nodata).&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface_params.py" line="131"/>
        <source>&lt;p&gt;&lt;b&gt;Conditions and the paper&lt;/b&gt;: soil water content (%) lowers the shear strength (§3.2.4, eq 3.21, table 3.6); the safe wheel load comes from plasticity theory (eq 3.10–3.16), on frozen ground from the frost plate (eq 3.22–3.23, frost depth in m); sinkage and rolling resistance follow eq 3.17–3.20; snow depth (m) gives the snow resistance F_S (eq 3.5 low, 3.6 high density) and is no-go above 30 % of the tyre diameter (50 % with chains, §3.2.1); obstacles (summed height per metre, m/m) give μ_o (eq 3.4) and the highest obstacle (m) is no-go above the ground clearance (§3.1.2); lake ice follows table 3.7 (§3.2.6).&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Olosuhteet ja malli&lt;/b&gt;: maan vesipitoisuus (%) pienentää leikkauslujuutta (§3.2.4, kaava 3.21, taulukko 3.6); turvallinen pyöräkuorma saadaan plastisuusteoriasta (kaavat 3.10–3.16), roudassa routalaatasta (kaavat 3.22–3.23, roudan syvyys m); uppouma ja vierintävastus noudattavat kaavoja 3.17–3.20; lumensyvyys (m) antaa lumivastuksen F_S (kaava 3.5 pieni, 3.6 suuri tiheys) ja on ajokelvoton yli 30 %:ssa renkaan halkaisijasta (ketjuilla 50 %, §3.2.1); esteet (yhteenlaskettu korkeus metriä kohti, m/m) antavat kertoimen μ_o (kaava 3.4), ja korkein este (m) on ajokelvoton maavaran ylittyessä (§3.1.2); järvijää noudattaa taulukkoa 3.7 (§3.2.6).&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface_params.py" line="139"/>
        <source>&lt;p&gt;&lt;b&gt;Moisture beyond eq 3.21&lt;/b&gt; (docs/model.md): wetter than the soil's natural moisture, Young's modulus falls towards the lower bound of the soil table's range (more sinkage, eq 3.19) and the unit weight of the frictional bearing term becomes buoyant towards the wet end (liquid limit, or saturation: the water-table correction); drier than natural, E rises towards the upper bound. At the natural moisture every value is the soil table's.&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Kosteus yhtälön 3.21 lisäksi&lt;/b&gt; (docs/model.md): maalajin luontaista kosteutta märempänä kimmomoduuli pienenee kohti maalajitaulukon vaihteluvälin alarajaa (enemmän uppoamaa, yhtälö 3.19) ja kitkamaan kantavuustermin tilavuuspaino muuttuu kohti märkää ääripäätä (juoksuraja tai kyllästys) vedenalaiseksi eli nosteen vähentämäksi (pohjavesikorjaus); luontaista kuivempana E kasvaa kohti ylärajaa. Luontaisessa kosteudessa kaikki arvot ovat maalajitaulukon.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface_params.py" line="145"/>
        <source>&lt;p&gt;&lt;b&gt;Metsäkeskus stand data&lt;/b&gt;: with &lt;i&gt;Soil codes are&lt;/i&gt; (SOIL_CODE_LIST) = metsakeskus the soil codes are the soil types (field &lt;code&gt;soiltype&lt;/code&gt;) of the Finnish Forest Centre's open forest data, mapped onto the soil table as listed in resources/metsakeskus_soiltypes.csv (docs/model.md); a stand layer is the soil input as it is, with SOIL_FIELD = soiltype.&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Metsäkeskuksen kuviotiedot&lt;/b&gt;: kun &lt;i&gt;Maalajikoodit ovat&lt;/i&gt; (SOIL_CODE_LIST) = metsakeskus, maalajikoodit ovat Suomen metsäkeskuksen avoimen metsätiedon maaperäkoodeja (kenttä &lt;code&gt;soiltype&lt;/code&gt;), jotka vastaavat maalajitaulukon rivejä tiedoston resources/metsakeskus_soiltypes.csv mukaan (docs/model.md); kuviotaso kelpaa maalajisyötteeksi sellaisenaan, SOIL_FIELD = soiltype.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface_params.py" line="150"/>
        <source>&lt;p&gt;&lt;b&gt;Large grids&lt;/b&gt;: DASK_SCHEDULER runs the blocks on a Dask cluster (&lt;code&gt;local:N&lt;/code&gt;: N worker processes on this machine; &lt;code&gt;tcp://HOST:PORT&lt;/code&gt;: an existing scheduler whose workers see the input and output folders); empty uses every core of this machine. An output path ending in &lt;code&gt;.vrt&lt;/code&gt; is written as compressed GeoTIFF tiles in the folder &lt;i&gt;name&lt;/i&gt;_tiles beside it, by the workers in parallel, with the VRT over them. The cells are the same either way.&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Suuret hilat&lt;/b&gt;: DASK_SCHEDULER laskee lohkot Dask-klusterissa (&lt;code&gt;local:N&lt;/code&gt;: N työprosessia tällä koneella; &lt;code&gt;tcp://PALVELIN:PORTTI&lt;/code&gt;: olemassa oleva ajoitin, jonka työprosessit näkevät syöte- ja tuloskansiot); tyhjä käyttää tämän koneen kaikkia ytimiä. Tulos, jonka polku päättyy &lt;code&gt;.vrt&lt;/code&gt;, kirjoitetaan pakattuina GeoTIFF-ruutuina sen viereiseen kansioon &lt;i&gt;nimi&lt;/i&gt;_tiles, työprosessien rinnakkain kirjoittamina, ja VRT niiden päälle. Solut ovat samat kummin tahansa.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface_params.py" line="166"/>
        <location filename="../algorithms/route_common.py" line="69"/>
        <location filename="../algorithms/wetness.py" line="130"/>
        <source>DEM (metres, projected CRS): defines the grid</source>
        <translation>Korkeusmalli (metrit, tasokoordinaatisto): määrää hilan</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface_params.py" line="167"/>
        <source>Reproject a geographic DEM to UTM</source>
        <translation>Projisoi maantieteellinen korkeusmalli UTM-tasoon</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface_params.py" line="174"/>
        <source>{0} raster [{1}] (overrides the value)</source>
        <translation>{0}, rasteri [{1}] (korvaa arvon)</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface_params.py" line="176"/>
        <source>Snow density (eq 3.5 low: 35·h, eq 3.6 high: 60·h)</source>
        <translation>Lumen tiheys (kaava 3.5 pieni: 35·h, kaava 3.6 suuri: 60·h)</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface_params.py" line="180"/>
        <location filename="../algorithms/sensitivity.py" line="143"/>
        <source>Tyre chains fitted</source>
        <translation>Rengasketjut asennettu</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface_params.py" line="181"/>
        <source>Water polygons (lakes, rivers): ice rules</source>
        <translation>Vesialueiden polygonit (järvet, joet): jään kantavuus</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface_params.py" line="187"/>
        <source>Disadvantage / forbidden polygons</source>
        <translation>Haitta- / kieltoalueiden polygonit</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface_params.py" line="190"/>
        <source>Coefficient of disadvantage (field or expression; may use @HOUR)</source>
        <translation>Haittakerroin (kenttä tai lauseke; voi käyttää muuttujaa @HOUR)</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface_params.py" line="192"/>
        <source>Hour of the day (for the disadvantage expression)</source>
        <translation>Vuorokauden tunti (haittakerroinlausekkeelle)</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface_params.py" line="195"/>
        <source>Clearance polygons (gates, underpasses)</source>
        <translation>Läpikulkurajoitusten polygonit (portit, alikulut)</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface_params.py" line="197"/>
        <source>Maximum passable width field [m]</source>
        <translation>Suurimman sallitun leveyden kenttä [m]</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface_params.py" line="200"/>
        <source>Maximum passable height field [m]</source>
        <translation>Suurimman sallitun korkeuden kenttä [m]</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface_params.py" line="204"/>
        <source>Rows per processing block (empty: automatic)</source>
        <translation>Rivejä käsittelylohkossa (tyhjä: automaattinen)</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface_params.py" line="215"/>
        <source>{0}: {1} must be between {2} and {3} {4}, got {5}.</source>
        <translation>{0}: arvon {1} on oltava välillä {2} … {3} {4}, annettu {5}.</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface_params.py" line="221"/>
        <location filename="../algorithms/route_common.py" line="185"/>
        <source>DEM: every cell is nodata; give a DEM with heights.</source>
        <translation>DEM: jokainen solu on vailla arvoa; anna korkeusmalli, jossa on korkeuksia.</translation>
    </message>
    <message>
        <location filename="../algorithms/costsurface_params.py" line="225"/>
        <source>CLEARANCE: choose CLEARANCE_WIDTH_FIELD and/or CLEARANCE_HEIGHT_FIELD.</source>
        <translation>CLEARANCE: valitse CLEARANCE_WIDTH_FIELD ja/tai CLEARANCE_HEIGHT_FIELD.</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_report.py" line="30"/>
        <location filename="../algorithms/frost_report.py" line="31"/>
        <location filename="../algorithms/frostdepth.py" line="197"/>
        <source>Frost season report</source>
        <translation>Routakauden raportti</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_report.py" line="33"/>
        <source>Daily series {0} … {1} ({2} days). Evaluated day {3}: cold content F = {4:.0f} °C·h, snow-modified F_mod = {5:.0f} °C·h, thaw sum P = {6:.0f} °C·h.</source>
        <translation>Päiväsarja {0} … {1} ({2} päivää). Arvioitu päivä {3}: pakkassumma F = {4:.0f} °C·h, lumella korjattu F_mod = {5:.0f} °C·h, sulamissumma P = {6:.0f} °C·h.</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_report.py" line="39"/>
        <source>Cold content given: F = {0:.0f} °C·h (bare ground); no thaw.</source>
        <translation>Pakkassumma annettu: F = {0:.0f} °C·h (paljas maa); ei sulamista.</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_report.py" line="41"/>
        <source>snow depth per cell from SNOW_DEPTH_RASTER (the table and chart use SNOW_DEPTH_M = {0:g} m)</source>
        <translation>lumensyvyys soluittain SNOW_DEPTH_RASTER-rasterista (taulukko ja kaavio käyttävät arvoa SNOW_DEPTH_M = {0:g} m)</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_report.py" line="42"/>
        <source>snow depth from the series, day by day</source>
        <translation>lumensyvyys sarjasta, päivä päivältä</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_report.py" line="43"/>
        <source>snow depth {0:g} m</source>
        <translation>lumensyvyys {0:g} m</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_report.py" line="44"/>
        <source>Snow</source>
        <translation>Lumi</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_report.py" line="45"/>
        <source>Frost depth z = k·√F_mod (eq 6.1, 6.2), thaw depth d = 1.1·√P (eq 6.3, at most z). The frost depth raster holds the bearing frost (z while the surface is frozen, 0 after the surface thaws).</source>
        <translation>Roudan syvyys z = k·√F_mod (kaavat 6.1, 6.2), sulamissyvyys d = 1,1·√P (kaava 6.3, enintään z). Roudan syvyyden rasterissa on kantava routa (z niin kauan kuin pinta on jäässä, 0 pinnan sulettua).</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_report.py" line="49"/>
        <source>No soil class on the grid.</source>
        <translation>Hilalla ei ole yhtään maalajiluokkaa.</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_report.py" line="54"/>
        <source>Evaluated day, per soil class</source>
        <translation>Arvioitu päivä maalajiluokittain</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_report.py" line="56"/>
        <source>Code</source>
        <translation>Koodi</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_report.py" line="56"/>
        <source>Soil</source>
        <translation>Maalaji</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_report.py" line="56"/>
        <source>Cold content F_mod [°C·h]</source>
        <translation>Pakkassumma F_mod [°C·h]</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_report.py" line="56"/>
        <location filename="../algorithms/sensitivity.py" line="144"/>
        <source>Frost depth [m]</source>
        <translation>Roudan syvyys [m]</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_report.py" line="56"/>
        <location filename="../algorithms/frostdepth.py" line="89"/>
        <source>Thaw depth [m]</source>
        <translation>Sulamissyvyys [m]</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_report.py" line="57"/>
        <source>Bearing frost [m]</source>
        <translation>Kantava routa [m]</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_report.py" line="79"/>
        <source>frost</source>
        <translation>routa</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_report.py" line="81"/>
        <source>thaw</source>
        <translation>sulaminen</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_report.py" line="82"/>
        <source>Frost (solid) and thaw (dashed) depth through the season</source>
        <translation>Roudan (yhtenäinen viiva) ja sulamisen (katkoviiva) syvyys kauden aikana</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_report.py" line="83"/>
        <source>depth below ground [m]</source>
        <translation>syvyys maanpinnasta [m]</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_report.py" line="85"/>
        <source>daily mean air temperature [°C]</source>
        <translation>vuorokauden keskilämpötila [°C]</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_series.py" line="53"/>
        <source>the temperature series has no rows</source>
        <translation>lämpötilasarjassa ei ole rivejä</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_series.py" line="54"/>
        <source>row {0}: '{1}' is not a date (use yyyy-mm-dd)</source>
        <translation>rivi {0}: '{1}' ei ole päivämäärä (käytä muotoa vvvv-kk-pp)</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_series.py" line="55"/>
        <source>row {0} ({1}): snow depth is not a number: {2!r}</source>
        <translation>rivi {0} ({1}): lumensyvyys ei ole luku: {2!r}</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_series.py" line="56"/>
        <source>row {0} ({1}): temperature is not a number: {2!r}</source>
        <translation>rivi {0} ({1}): lämpötila ei ole luku: {2!r}</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_series.py" line="57"/>
        <source>row {0} ({1}): the daily mean temperature is missing</source>
        <translation>rivi {0} ({1}): vuorokauden keskilämpötila puuttuu</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_series.py" line="58"/>
        <source>row {0} ({1}): daily mean temperature {2:g} °C is outside the plausible range {3:g} … {4:g} °C; a missing-value code such as -9999, -99 or 9999 must be removed or replaced by a measured value</source>
        <translation>rivi {0} ({1}): vuorokauden keskilämpötila {2:g} °C on uskottavan välin {3:g} … {4:g} °C ulkopuolella; puuttuvan arvon koodi kuten -9999, -99 tai 9999 on poistettava tai korvattava mitatulla arvolla</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_series.py" line="62"/>
        <source>rows {0} and {1}: duplicate date {2}</source>
        <translation>rivit {0} ja {1}: sama päivämäärä {2} kahdesti</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_series.py" line="63"/>
        <source>rows {0} and {1}: dates are not sorted ({2} is followed by {3}); sort the series by date</source>
        <translation>rivit {0} ja {1}: päivämäärät eivät ole järjestyksessä ({2} ennen päivää {3}); järjestä sarja päivämäärän mukaan</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_series.py" line="65"/>
        <source>rows {0} and {1}: the temperatures of {2}…{3} are missing (the series needs one row per day)</source>
        <translation>rivit {0} ja {1}: päivien {2}…{3} lämpötilat puuttuvat (sarjassa on oltava yksi rivi päivää kohden)</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_series.py" line="67"/>
        <source>rows {0}…{1}: the daily mean temperature of {2}…{3} is missing ({4} days; at most {5} are filled by interpolation)</source>
        <translation>rivit {0}…{1}: vuorokauden keskilämpötila puuttuu päiviltä {2}…{3} ({4} päivää; enintään {5} täydennetään interpoloimalla)</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_series.py" line="70"/>
        <source>rows {0}…{1}: the daily mean temperature of {2}…{3} is missing at the start or end of the series (nothing to interpolate from); remove those rows</source>
        <translation>rivit {0}…{1}: vuorokauden keskilämpötila puuttuu päiviltä {2}…{3} sarjan alusta tai lopusta (interpoloinnille ei ole lähtöarvoa); poista nämä rivit</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_series.py" line="73"/>
        <source>the file holds {0} stations ({1}); download one station per file</source>
        <translation>tiedostossa on {0} havaintoasemaa ({1}); lataa yksi asema tiedostoa kohti</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_series.py" line="75"/>
        <source>rows {0} and {1}: {2} has observations at {3} and {4}; the series needs daily observations (one row per day)</source>
        <translation>rivit {0} ja {1}: päivällä {2} on havaintoja kello {3} ja {4}; sarjaan tarvitaan vuorokausihavainnot (yksi rivi päivää kohden)</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_series.py" line="77"/>
        <source>no daily mean temperature column (one of {0}); columns: {1}</source>
        <translation>vuorokauden keskilämpötilan saraketta ei ole (jokin näistä: {0}); sarakkeet: {1}</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_series.py" line="79"/>
        <source>row {0} ({1}): negative snow depth {2:g} m</source>
        <translation>rivi {0} ({1}): negatiivinen lumensyvyys {2:g} m</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_series.py" line="80"/>
        <source>{0} is outside the temperature series ({1} … {2})</source>
        <translation>{0} on lämpötilasarjan ({1} … {2}) ulkopuolella</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_series.py" line="100"/>
        <source>TEMPERATURES: the table could not be read.</source>
        <translation>TEMPERATURES: taulukkoa ei voitu lukea.</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_series.py" line="113"/>
        <source>TEMPERATURES ({0}): {1}</source>
        <translation>TEMPERATURES ({0}): {1}</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_series.py" line="122"/>
        <source>{0}: TEMPERATURES has no column '{1}' (columns: {2}).</source>
        <translation>{0}: TEMPERATURES-taulukossa ei ole saraketta '{1}' (sarakkeet: {2}).</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_series.py" line="146"/>
        <source>member {0}: {1}</source>
        <translation>jäsen {0}: {1}</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_series.py" line="149"/>
        <source>Temperature series: {0} days, {1} … {2}{3}.</source>
        <translation>Lämpötilasarja: {0} päivää, {1} … {2}{3}.</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_series.py" line="150"/>
        <source>, with snow depths</source>
        <translation>, lumensyvyyksineen</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_series.py" line="152"/>
        <source>{0} members (column member): the depth rasters get one band per member.</source>
        <translation>{0} jäsentä (sarake member): syvyysrastereihin tulee yksi kanava jäsentä kohden.</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_series.py" line="165"/>
        <source>Temperature series: FMI download, station '{0}', {1} days, {2} … {3}; temperature from '{4}'{5}.</source>
        <translation>Lämpötilasarja: Ilmatieteen laitoksen lataus, asema '{0}', {1} päivää, {2} … {3}; lämpötila sarakkeesta '{4}'{5}.</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_series.py" line="168"/>
        <source>, snow depth from '{0}' (cm; -1 = no snow)</source>
        <translation>, lumensyvyys sarakkeesta '{0}' (cm; -1 = ei lunta)</translation>
    </message>
    <message>
        <location filename="../algorithms/frost_series.py" line="170"/>
        <source>TEMPERATURES: the daily mean temperature is missing ('-') on {0}; filled by linear interpolation between the neighbouring days.</source>
        <translation>TEMPERATURES: vuorokauden keskilämpötila puuttuu ('-') päiviltä {0}; täydennetty lineaarisesti interpoloimalla viereisten päivien välillä.</translation>
    </message>
    <message>
        <location filename="../algorithms/frostdepth.py" line="87"/>
        <source>Frost depth (bearing) [m]</source>
        <translation>Roudan syvyys (kantava) [m]</translation>
    </message>
    <message>
        <location filename="../algorithms/frostdepth.py" line="88"/>
        <source>Frost depth (m)</source>
        <translation>Roudan syvyys (m)</translation>
    </message>
    <message>
        <location filename="../algorithms/frostdepth.py" line="90"/>
        <source>Thaw depth (m)</source>
        <translation>Sulamissyvyys (m)</translation>
    </message>
    <message>
        <location filename="../algorithms/frostdepth.py" line="91"/>
        <source>Frost front depth [m]</source>
        <translation>Routarajan syvyys [m]</translation>
    </message>
    <message>
        <location filename="../algorithms/frostdepth.py" line="92"/>
        <source>Frost front (m)</source>
        <translation>Routaraja (m)</translation>
    </message>
    <message>
        <location filename="../algorithms/frostdepth.py" line="118"/>
        <source>frost,thaw,Stefan,cold content,degree hours,snow,season,weather,temperature</source>
        <translation>routa,roudan syvyys,sulaminen,Stefan,pakkassumma,astetunnit,lumi,kausi,sää,lämpötila,frost,thaw,Stefan,cold content,degree hours,snow,season,weather,temperature</translation>
    </message>
    <message>
        <location filename="../algorithms/frostdepth.py" line="124"/>
        <location filename="../model/conditions.py" line="76"/>
        <source>Frost depth</source>
        <translation>Roudan syvyys</translation>
    </message>
    <message>
        <location filename="../algorithms/frostdepth.py" line="127"/>
        <source>&lt;p&gt;Frost and thaw depth on the soil grid for one day, from the paper's Weather object (§6): Stefan's formula z = k·√F (eq 6.1, z in cm, F in °C·h, k of table 6.1 from the soil table's &lt;code&gt;stefan_k&lt;/code&gt;), the snow insulation coefficient F_mod = a·F (eq 6.2, table 6.2, linear between rows) and the thaw depth d = 1.1·√P (eq 6.3, P = positive degree-hours).&lt;/p&gt;&lt;p&gt;&lt;b&gt;Weather input&lt;/b&gt;, one of:&lt;ul&gt;&lt;li&gt;&lt;b&gt;TEMPERATURES&lt;/b&gt;: a table layer or CSV file with one row per day: date (yyyy-mm-dd), daily mean air temperature (°C) and optionally snow depth (m). Column names in DATE_FIELD, TEMP_FIELD, SNOW_FIELD (defaults date, temp_c, snow_m). Dates must be sorted and consecutive, every temperature present; empty snow cells are interpolated. Or the daily observation CSV of the Finnish Meteorological Institute's download service as it comes (told from its Vuosi/Year, Kuukausi/Month, Päivä/Day columns): daily mean temperature from 'Ilman keskilämpötila [°C]' / 'Average temperature [°C]', snow from 'Lumensyvyys [cm]' / 'Snow depth [cm]' (cm, -1 = no snow); '-' is missing: up to {0} missing days in a row are interpolated (with a warning), longer gaps are refused; one station per file. &lt;b&gt;DATE&lt;/b&gt; is the day evaluated (default: the last day). Cold content F sums 24·|T| over the frost days from the first row; warm days build the thaw sum P, which frost days refreeze.&lt;/li&gt;&lt;li&gt;&lt;b&gt;COLD_CONTENT_CH&lt;/b&gt; (°C·h, bare ground) and/or a &lt;b&gt;COLD_CONTENT_RASTER&lt;/b&gt;: no thaw.&lt;/li&gt;&lt;/ul&gt;&lt;/p&gt;&lt;p&gt;&lt;b&gt;Snow&lt;/b&gt;: SNOW_DEPTH_RASTER (m, per cell) wins over the series' snow column, which wins over SNOW_DEPTH_M.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Outputs&lt;/b&gt; (float32 GeoTIFF on the soil grid, m, nodata where the soil is unknown):&lt;ul&gt;&lt;li&gt;&lt;b&gt;OUTPUT_FROST_DEPTH&lt;/b&gt;: frost that bears, for the cost surface's FROST_DEPTH_RASTER — the Stefan frost depth while the surface is frozen, 0 once the surface has thawed (a thawed, over-saturated layer on frozen ground gives no pressure-spreading plate, §6.1);&lt;/li&gt;&lt;li&gt;&lt;b&gt;OUTPUT_THAW_DEPTH&lt;/b&gt;: thawed surface layer;&lt;/li&gt;&lt;li&gt;OUTPUT_FROST_FRONT (optional): the depth of the frost front k·√F_mod whatever the thaw.&lt;/li&gt;&lt;/ul&gt;The season table (CSV) gives per soil class and day the cold content (snow-modified), frost depth (front), thaw depth, thaw sum and bearing frost; the HTML report charts it.&lt;/p&gt;&lt;p&gt;Soil: SOIL raster (its grid is used) or SOIL_VECTOR polygons + SOIL_FIELD, rasterized on GRID (e.g. the DEM of the cost surface) or at CELL_SIZE over the polygons.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Roudan ja sulamisen syvyys maalajihilalla yhtenä päivänä mallin Sää-oliosta (§6): Stefanin kaava z = k·√F (kaava 6.1, z cm, F °C·h, taulukon 6.1 k maalajitaulukon sarakkeesta &lt;code&gt;stefan_k&lt;/code&gt;), lumen eristävyyskerroin F_mod = a·F (kaava 6.2, taulukko 6.2, rivien välillä lineaarisesti) ja sulamissyvyys d = 1,1·√P (kaava 6.3, P = positiiviset astetunnit).&lt;/p&gt;&lt;p&gt;&lt;b&gt;Säätieto&lt;/b&gt;, yksi seuraavista:&lt;ul&gt;&lt;li&gt;&lt;b&gt;TEMPERATURES&lt;/b&gt;: taulukkotaso tai CSV-tiedosto, jossa on rivi päivää kohti: päivämäärä (vvvv-kk-pp), vuorokauden keskilämpötila (°C) ja valinnaisesti lumensyvyys (m). Sarakkeiden nimet annetaan parametreissa DATE_FIELD, TEMP_FIELD, SNOW_FIELD (oletukset date, temp_c, snow_m). Päivämäärien on oltava järjestyksessä ja peräkkäisiä ja jokaisen lämpötilan annettu; tyhjät lumisolut interpoloidaan. Tai Ilmatieteen laitoksen havaintojen latauspalvelun vuorokausihavaintojen CSV-tiedosto sellaisenaan (tunnistetaan sarakkeista Vuosi/Year, Kuukausi/Month, Päivä/Day): vuorokauden keskilämpötila sarakkeesta 'Ilman keskilämpötila [°C]' / 'Average temperature [°C]', lumi sarakkeesta 'Lumensyvyys [cm]' / 'Snow depth [cm]' (cm, -1 = ei lunta); '-' on puuttuva arvo: enintään {0} peräkkäistä puuttuvaa päivää interpoloidaan (varoituksen kera), pidemmät aukot hylätään; yksi asema tiedostossa. &lt;b&gt;DATE&lt;/b&gt; on arvioitava päivä (oletus: viimeinen päivä). Pakkassumma F summaa 24·|T| pakkaspäiviltä ensimmäisestä rivistä alkaen; lämpimät päivät kerryttävät sulamissummaa P, jonka pakkaspäivät jäädyttävät takaisin.&lt;/li&gt;&lt;li&gt;&lt;b&gt;COLD_CONTENT_CH&lt;/b&gt; (°C·h, paljas maa) ja/tai &lt;b&gt;COLD_CONTENT_RASTER&lt;/b&gt;: ei sulamista.&lt;/li&gt;&lt;/ul&gt;&lt;/p&gt;&lt;p&gt;&lt;b&gt;Lumi&lt;/b&gt;: SNOW_DEPTH_RASTER (m, soluittain) ohittaa sarjan lumisarakkeen, joka ohittaa arvon SNOW_DEPTH_M.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Tulokset&lt;/b&gt; (float32-GeoTIFF maalajihilalla, m, nodata missä maalaji on tuntematon):&lt;ul&gt;&lt;li&gt;&lt;b&gt;OUTPUT_FROST_DEPTH&lt;/b&gt;: kantava routa kustannuspinnan FROST_DEPTH_RASTER-syötteeksi — Stefanin roudan syvyys niin kauan kuin pinta on jäässä, 0 kun pinta on sulanut (jäätyneen maan päällä oleva sulanut, vedellä kyllästynyt kerros ei muodosta painetta jakavaa laattaa, §6.1);&lt;/li&gt;&lt;li&gt;&lt;b&gt;OUTPUT_THAW_DEPTH&lt;/b&gt;: sulanut pintakerros;&lt;/li&gt;&lt;li&gt;OUTPUT_FROST_FRONT (valinnainen): routarajan syvyys k·√F_mod sulamisesta riippumatta.&lt;/li&gt;&lt;/ul&gt;Kausitaulukko (CSV) antaa maalajiluokittain ja päivittäin pakkassumman (lumella korjattu), roudan syvyyden (routaraja), sulamissyvyyden, sulamissumman ja kantavan roudan; HTML-raportti piirtää sen kaaviona.&lt;/p&gt;&lt;p&gt;Maalaji: SOIL-rasteri (sen hilaa käytetään) tai SOIL_VECTOR-polygonit ja SOIL_FIELD, rasteroituna hilalle GRID (esim. kustannuspinnan korkeusmalli) tai solukoolla CELL_SIZE polygonien alueelle.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../algorithms/frostdepth.py" line="157"/>
        <source>&lt;p&gt;&lt;b&gt;Ensembles&lt;/b&gt;: when the TEMPERATURES table has a &lt;code&gt;member&lt;/code&gt; column (e.g. the 51 members of a seasonal weather forecast), each member is its own daily series and the depth rasters get one band per member, in the order the members first appear; the season table and the report are those of the first member. &lt;i&gt;Trafficability risk&lt;/i&gt; takes the frost depth raster as an ensemble: its member i uses band i mod n.&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Parviennusteet&lt;/b&gt;: kun TEMPERATURES-taulukossa on sarake &lt;code&gt;member&lt;/code&gt; (esim. kausiennusteen 51 jäsentä), jokainen jäsen on oma päivittäinen sarjansa ja syvyysrastereihin tulee yksi kanava jäsentä kohden, siinä järjestyksessä kuin jäsenet ensimmäisen kerran esiintyvät; kausitaulukko ja raportti ovat ensimmäisen jäsenen. &lt;i&gt;Kulkukelpoisuusriski&lt;/i&gt; käyttää routasyvyysrasteria parvena: sen jäsen i käyttää kanavaa i mod n.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../algorithms/frostdepth.py" line="169"/>
        <source>Grid raster for soil polygons (e.g. the DEM)</source>
        <translation>Hilarasteri maalajipolygoneille (esim. korkeusmalli)</translation>
    </message>
    <message>
        <location filename="../algorithms/frostdepth.py" line="171"/>
        <source>Cell size for soil polygons without a grid raster [m]</source>
        <translation>Solukoko maalajipolygoneille ilman hilarasteria [m]</translation>
    </message>
    <message>
        <location filename="../algorithms/frostdepth.py" line="174"/>
        <source>Daily temperatures (table or CSV)</source>
        <translation>Vuorokauden lämpötilat (taulukko tai CSV)</translation>
    </message>
    <message>
        <location filename="../algorithms/frostdepth.py" line="176"/>
        <source>Date column</source>
        <translation>Päivämääräsarake</translation>
    </message>
    <message>
        <location filename="../algorithms/frostdepth.py" line="178"/>
        <source>Daily mean air temperature column [°C]</source>
        <translation>Vuorokauden keskilämpötilan sarake [°C]</translation>
    </message>
    <message>
        <location filename="../algorithms/frostdepth.py" line="180"/>
        <source>Snow depth column [m] (optional)</source>
        <translation>Lumensyvyyden sarake [m] (valinnainen)</translation>
    </message>
    <message>
        <location filename="../algorithms/frostdepth.py" line="182"/>
        <source>Day to evaluate (yyyy-mm-dd; empty: last day of the series)</source>
        <translation>Arvioitava päivä (vvvv-kk-pp; tyhjä: sarjan viimeinen päivä)</translation>
    </message>
    <message>
        <location filename="../algorithms/frostdepth.py" line="184"/>
        <source>Cold content F, bare ground [°C·h] (instead of temperatures)</source>
        <translation>Pakkassumma F, paljas maa [°C·h] (lämpötilojen sijaan)</translation>
    </message>
    <message>
        <location filename="../algorithms/frostdepth.py" line="188"/>
        <source>Cold content raster [°C·h]</source>
        <translation>Pakkassummarasteri [°C·h]</translation>
    </message>
    <message>
        <location filename="../algorithms/frostdepth.py" line="189"/>
        <location filename="../algorithms/sensitivity.py" line="135"/>
        <source>Snow depth [m]</source>
        <translation>Lumensyvyys [m]</translation>
    </message>
    <message>
        <location filename="../algorithms/frostdepth.py" line="191"/>
        <source>Snow depth raster [m] (overrides)</source>
        <translation>Lumensyvyysrasteri [m] (ohittaa arvon)</translation>
    </message>
    <message>
        <location filename="../algorithms/frostdepth.py" line="194"/>
        <source>Season table per soil class</source>
        <translation>Kausitaulukko maalajiluokittain</translation>
    </message>
    <message>
        <location filename="../algorithms/frostdepth.py" line="195"/>
        <location filename="../algorithms/sensitivity.py" line="165"/>
        <source>CSV files (*.csv)</source>
        <translation>CSV-tiedostot (*.csv)</translation>
    </message>
    <message>
        <location filename="../algorithms/frostdepth.py" line="198"/>
        <location filename="../algorithms/machinereport.py" line="66"/>
        <location filename="../algorithms/sensitivity.py" line="167"/>
        <source>HTML files (*.html)</source>
        <translation>HTML-tiedostot (*.html)</translation>
    </message>
    <message>
        <location filename="../algorithms/frostdepth.py" line="207"/>
        <source>Give either TEMPERATURES or COLD_CONTENT_CH / COLD_CONTENT_RASTER, not both.</source>
        <translation>Anna joko TEMPERATURES tai COLD_CONTENT_CH / COLD_CONTENT_RASTER, ei molempia.</translation>
    </message>
    <message>
        <location filename="../algorithms/frostdepth.py" line="209"/>
        <source>Give the weather: TEMPERATURES (daily series) or COLD_CONTENT_CH / COLD_CONTENT_RASTER (°C·h).</source>
        <translation>Anna säätieto: TEMPERATURES (päivittäinen sarja) tai COLD_CONTENT_CH / COLD_CONTENT_RASTER (°C·h).</translation>
    </message>
    <message>
        <location filename="../algorithms/frostdepth.py" line="214"/>
        <source>COLD_CONTENT_CH must be between 0 and {0} °C·h, got {1}.</source>
        <translation>COLD_CONTENT_CH:n on oltava välillä 0 … {0} °C·h, annettu {1}.</translation>
    </message>
    <message>
        <location filename="../algorithms/frostdepth.py" line="219"/>
        <source>SNOW_DEPTH_M must be between 0 and {0} m, got {1}.</source>
        <translation>SNOW_DEPTH_M:n on oltava välillä 0 … {0} m, annettu {1}.</translation>
    </message>
    <message>
        <location filename="../algorithms/frostdepth.py" line="224"/>
        <location filename="../algorithms/frostdepth.py" line="253"/>
        <location filename="../algorithms/frostdepth.py" line="255"/>
        <source>DATE: {0}</source>
        <translation>DATE: {0}</translation>
    </message>
    <message>
        <location filename="../algorithms/frostdepth.py" line="261"/>
        <source>{0}: cold content F = {1:.0f} °C·h (snow-modified {2:.0f}), thaw sum P = {3:.0f} °C·h.</source>
        <translation>{0}: pakkassumma F = {1:.0f} °C·h (lumella korjattu {2:.0f}), sulamissumma P = {3:.0f} °C·h.</translation>
    </message>
    <message>
        <location filename="../algorithms/frostdepth.py" line="279"/>
        <source>Soil codes and weather rasters on the grid</source>
        <translation>Maalajikoodit ja säärasterit hilaan</translation>
    </message>
    <message>
        <location filename="../algorithms/frostdepth.py" line="281"/>
        <source>Frost and thaw depth block by block</source>
        <translation>Routa- ja sulamissyvyys lohko kerrallaan</translation>
    </message>
    <message>
        <location filename="../algorithms/frostdepth.py" line="283"/>
        <source>Season table and report</source>
        <translation>Kausitaulukko ja raportti</translation>
    </message>
    <message>
        <location filename="../algorithms/frostdepth.py" line="319"/>
        <source>Snow: SNOW_DEPTH_RASTER per cell.</source>
        <translation>Lumi: SNOW_DEPTH_RASTER soluittain.</translation>
    </message>
    <message>
        <location filename="../algorithms/frostdepth.py" line="321"/>
        <source>Snow: the series' snow depth column, day by day.</source>
        <translation>Lumi: sarjan lumensyvyyssarake, päivä päivältä.</translation>
    </message>
    <message>
        <location filename="../algorithms/frostdepth.py" line="323"/>
        <source>Snow: {0:g} m everywhere.</source>
        <translation>Lumi: {0:g} m kaikkialla.</translation>
    </message>
    <message>
        <location filename="../algorithms/frostdepth.py" line="338"/>
        <source>Soil code(s) {0} have no stefan_k in the soil table: their cells are nodata.</source>
        <translation>Maalajikoodeilla {0} ei ole maalajitaulukossa stefan_k-arvoa: niiden solut ovat nodata-arvoisia.</translation>
    </message>
    <message>
        <location filename="../algorithms/frostdepth.py" line="341"/>
        <source>No cell has a soil code: the rasters are all nodata.</source>
        <translation>Yhdelläkään solulla ei ole maalajikoodia: rasterit ovat kokonaan nodata-arvoisia.</translation>
    </message>
    <message>
        <location filename="../algorithms/frostdepth.py" line="344"/>
        <source>Deepest frost front {0:.2f} m, deepest thaw {1:.2f} m.</source>
        <translation>Syvin routaraja {0:.2f} m, syvin sulaminen {1:.2f} m.</translation>
    </message>
    <message>
        <location filename="../algorithms/frostdepth.py" line="354"/>
        <source>SOIL_VECTOR covers {0:.1f} % of the GRID cells; the other {1} cell(s) are nodata.</source>
        <translation>SOIL_VECTOR kattaa {0:.1f} % GRID-rasterin soluista; muut {1} solua ovat vailla arvoa.</translation>
    </message>
    <message>
        <location filename="../algorithms/frostdepth.py" line="358"/>
        <source>use COLD_CONTENT_CH</source>
        <translation>käyttävät arvoa COLD_CONTENT_CH</translation>
    </message>
    <message>
        <location filename="../algorithms/frostdepth.py" line="358"/>
        <source>are nodata</source>
        <translation>ovat vailla arvoa</translation>
    </message>
    <message>
        <location filename="../algorithms/frostdepth.py" line="359"/>
        <source>COLD_CONTENT_RASTER covers {0:.1f} % of the soil cells; the other {1} cell(s) {2}.</source>
        <translation>COLD_CONTENT_RASTER kattaa {0:.1f} % maalajisoluista; muut {1} solua {2}.</translation>
    </message>
    <message>
        <location filename="../algorithms/frostdepth.py" line="363"/>
        <source>SNOW_DEPTH_RASTER covers {0:.1f} % of the soil cells; the other {1} cell(s) use SNOW_DEPTH_M = {2:g} m.</source>
        <translation>SNOW_DEPTH_RASTER kattaa {0:.1f} % maalajisoluista; muut {1} solua käyttävät arvoa SNOW_DEPTH_M = {2:g} m.</translation>
    </message>
    <message>
        <location filename="../algorithms/frostdepth.py" line="426"/>
        <source>COLD_CONTENT_RASTER: negative cold content; F is always ≥ 0 °C·h.</source>
        <translation>COLD_CONTENT_RASTER: negatiivinen pakkassumma; F on aina ≥ 0 °C·h.</translation>
    </message>
    <message>
        <location filename="../algorithms/frostdepth.py" line="433"/>
        <source>SNOW_DEPTH_RASTER: negative snow depth.</source>
        <translation>SNOW_DEPTH_RASTER: negatiivinen lumensyvyys.</translation>
    </message>
    <message>
        <location filename="../algorithms/help_text.py" line="15"/>
        <source>&lt;h3&gt;No-go reason codes&lt;/h3&gt;&lt;p&gt;Bit flags: a cell that fails several limits holds their sum (e.g. 6 = bearing capacity 2 + snow 4); 0 is passable.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Ajokelvottomuuden syykoodit&lt;/h3&gt;&lt;p&gt;Bittiliput: solussa, joka ei täytä useaa rajaa, on niiden summa (esim. 6 = kantavuus 2 + lumi 4); 0 on ajettava.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../algorithms/icebearing.py" line="49"/>
        <location filename="../algorithms/icebearing.py" line="49"/>
        <location filename="../algorithms/icebearing.py" line="49"/>
        <location filename="../model/conditions.py" line="83"/>
        <source>Blue ice thickness [cm]</source>
        <translation>Teräsjään paksuus [cm]</translation>
    </message>
    <message>
        <location filename="../algorithms/icebearing.py" line="50"/>
        <location filename="../algorithms/icebearing.py" line="50"/>
        <location filename="../algorithms/icebearing.py" line="50"/>
        <location filename="../model/conditions.py" line="86"/>
        <source>Snow ice thickness [cm]</source>
        <translation>Kohvajään paksuus [cm]</translation>
    </message>
    <message>
        <location filename="../algorithms/icebearing.py" line="51"/>
        <location filename="../algorithms/icebearing.py" line="51"/>
        <location filename="../algorithms/icebearing.py" line="51"/>
        <location filename="../model/conditions.py" line="88"/>
        <source>Days with mean temperature above 0 °C</source>
        <translation>Päiviä, joiden keskilämpötila on yli 0 °C</translation>
    </message>
    <message>
        <location filename="../algorithms/icebearing.py" line="52"/>
        <location filename="../algorithms/icebearing.py" line="52"/>
        <location filename="../algorithms/icebearing.py" line="52"/>
        <location filename="../model/conditions.py" line="90"/>
        <source>Air temperature [°C]</source>
        <translation>Ilman lämpötila [°C]</translation>
    </message>
    <message>
        <location filename="../algorithms/icebearing.py" line="77"/>
        <source>air temperature {0:g} °C above +{1:g} °C: haulage on ice stops</source>
        <translation>ilman lämpötila {0:g} °C on yli +{1:g} °C: jäälläajo lopetetaan</translation>
    </message>
    <message>
        <location filename="../algorithms/icebearing.py" line="80"/>
        <source>effective ice {0:.1f} cm thinner than {1:g} cm (table 3.7): no safe mass</source>
        <translation>tehollinen jää {0:.1f} cm on ohuempi kuin {1:g} cm (taulukko 3.7): ei turvallista massaa</translation>
    </message>
    <message>
        <location filename="../algorithms/icebearing.py" line="85"/>
        <source>; {0:g} thaw day(s), {1:g} allowed without reduction, −{2:g} t</source>
        <translation>; {0:g} suojapäivää, {1:g} sallittu ilman vähennystä, −{2:g} t</translation>
    </message>
    <message>
        <location filename="../algorithms/icebearing.py" line="88"/>
        <source>thaw days used up the bearing capacity ({0:.1f} t by table 3.7{1})</source>
        <translation>suojapäivät kuluttivat kantavuuden ({0:.1f} t taulukon 3.7 mukaan{1})</translation>
    </message>
    <message>
        <location filename="../algorithms/icebearing.py" line="90"/>
        <source>machine {0:.1f} t heavier than the allowed {1:.1f} t (effective ice {2:.1f} cm{3})</source>
        <translation>kone {0:.1f} t on painavampi kuin sallittu {1:.1f} t (tehollinen jää {2:.1f} cm{3})</translation>
    </message>
    <message>
        <location filename="../algorithms/icebearing.py" line="92"/>
        <source>ok: machine {0:.1f} t ≤ allowed {1:.1f} t (effective ice {2:.1f} cm{3})</source>
        <translation>ok: kone {0:.1f} t ≤ sallittu {1:.1f} t (tehollinen jää {2:.1f} cm{3})</translation>
    </message>
    <message>
        <location filename="../algorithms/icebearing.py" line="110"/>
        <source>ice,lake,bearing capacity,winter road,thaw,table 3.7,go no-go</source>
        <translation>jää,järvi,kantavuus,jäätie,talvitie,teräsjää,kohvajää,sulaminen,taulukko 3.7,ice,lake,bearing capacity,winter road,thaw,table 3.7,go no-go</translation>
    </message>
    <message>
        <location filename="../algorithms/icebearing.py" line="116"/>
        <location filename="../algorithms/icebearing.py" line="141"/>
        <source>Ice bearing</source>
        <translation>Jään kantavuus</translation>
    </message>
    <message>
        <location filename="../algorithms/icebearing.py" line="119"/>
        <source>&lt;p&gt;Checks lake and river ice for a machine (§3.2.6, table 3.7, Puutavaran veteen- ja jäälleajo 1991). Effective ice depth = blue ice + ½ snow ice (cm). The allowed vehicle mass is table 3.7, linear between its rows; below 20 cm no mass is allowed, above 105 cm it stays 60 t. Each day with mean temperature above 0 °C takes 5 t off; ice thicker than 105 cm allows one such day per full 10 cm above 105 cm without reduction. Above +4 °C haulage on ice stops.&lt;/p&gt;&lt;p&gt;Values come from the feature fields (ICE_BLUE_FIELD, ICE_SNOW_FIELD, THAW_DAYS_FIELD, AIR_TEMP_FIELD) where set and not NULL, else from the constants. The output copies the WATER polygons with effective_ice_cm, allowed_mass_t, machine_mass_t (total mass M_T + M_L + M_B), go (1/0: machine mass ≤ allowed mass) and reason.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Tarkistaa järvi- ja jokijään kantavuuden koneelle (§3.2.6, taulukko 3.7, Puutavaran veteen- ja jäälleajo 1991). Tehollinen jään paksuus = teräsjää + ½ kohvajää (cm). Sallittu ajoneuvon massa saadaan taulukosta 3.7, rivien välillä lineaarisesti; alle 20 cm:n jäällä massaa ei sallita, yli 105 cm:n jäällä se pysyy 60 tonnissa. Jokainen päivä, jonka keskilämpötila on yli 0 °C, vähentää 5 t; yli 105 cm paksu jää sallii yhden tällaisen päivän jokaista täyttä 10 cm:ä kohti yli 105 cm:n ilman vähennystä. Yli +4 °C:ssa jäälläajo lopetetaan.&lt;/p&gt;&lt;p&gt;Arvot luetaan kohteiden kentistä (ICE_BLUE_FIELD, ICE_SNOW_FIELD, THAW_DAYS_FIELD, AIR_TEMP_FIELD), kun ne on asetettu eivätkä ole NULL, muuten vakioista. Tulos kopioi WATER-polygonit ja lisää kentät effective_ice_cm, allowed_mass_t, machine_mass_t (kokonaismassa M_T + M_L + M_B), go (1/0: koneen massa ≤ sallittu massa) ja reason.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../algorithms/icebearing.py" line="132"/>
        <source>Water polygons (lakes, rivers)</source>
        <translation>Vesialueiden polygonit (järvet, joet)</translation>
    </message>
    <message>
        <location filename="../algorithms/icebearing.py" line="138"/>
        <source>{0}: field (overrides the value per feature)</source>
        <translation>{0}: kenttä (ohittaa arvon kohteittain)</translation>
    </message>
    <message>
        <location filename="../algorithms/icebearing.py" line="150"/>
        <source>{0}: {1} must be between {2:g} and {3:g}, got {4:g}.</source>
        <translation>{0}: arvon {1} on oltava välillä {2:g} … {3:g}, annettu {4:g}.</translation>
    </message>
    <message>
        <location filename="../algorithms/icebearing.py" line="159"/>
        <source>WATER: the layer could not be read.</source>
        <translation>WATER: tasoa ei voitu lukea.</translation>
    </message>
    <message>
        <location filename="../algorithms/icebearing.py" line="167"/>
        <source>{0}: WATER has no field '{1}'.</source>
        <translation>{0}: WATER-tasolla ei ole kenttää '{1}'.</translation>
    </message>
    <message>
        <location filename="../algorithms/icebearing.py" line="171"/>
        <source>WATER has a field '{0}', but {1} is not set: the constant {2} = {3:g} was used for every lake. Set {1} to '{0}' to use the lakes' own values.</source>
        <translation>WATER-tasolla on kenttä '{0}', mutta {1} ei ole asetettu: kaikille järville käytettiin vakiota {2} = {3:g}. Aseta {1} arvoon '{0}', niin järvien omia arvoja käytetään.</translation>
    </message>
    <message>
        <location filename="../algorithms/icebearing.py" line="178"/>
        <source>WATER already has a field '{0}'; rename it (the output adds {1}).</source>
        <translation>WATER-tasolla on jo kenttä '{0}'; nimeä se uudelleen (tulos lisää kentät {1}).</translation>
    </message>
    <message>
        <location filename="../algorithms/icebearing.py" line="183"/>
        <source>Reading the ice values of the lakes</source>
        <translation>Järvien jääarvojen luku</translation>
    </message>
    <message>
        <location filename="../algorithms/icebearing.py" line="194"/>
        <source>Ice bearing per lake</source>
        <translation>Jään kantavuus järvittäin</translation>
    </message>
    <message>
        <location filename="../algorithms/icebearing.py" line="214"/>
        <source>{0} of {1} water feature(s) carry the machine ({2:.1f} t).</source>
        <translation>{0}/{1} vesialueen kohdetta kantaa koneen ({2:.1f} t).</translation>
    </message>
    <message>
        <location filename="../algorithms/icebearing.py" line="234"/>
        <source>{0}: feature {1}: '{2}' is not a number.</source>
        <translation>{0}: kohde {1}: '{2}' ei ole luku.</translation>
    </message>
    <message>
        <location filename="../algorithms/icebearing.py" line="236"/>
        <source>negative</source>
        <translation>negatiivinen</translation>
    </message>
    <message>
        <location filename="../algorithms/icebearing.py" line="236"/>
        <source>out of range</source>
        <translation>sallitun välin ulkopuolella</translation>
    </message>
    <message>
        <location filename="../algorithms/icebearing.py" line="237"/>
        <source>{0}: feature {1}: {2} {3} = {4:g} (allowed {5:g} … {6:g}).</source>
        <translation>{0}: kohde {1}: {2} {3} = {4:g} (sallittu {5:g} … {6:g}).</translation>
    </message>
    <message>
        <location filename="../algorithms/icebearing.py" line="242"/>
        <source>{0}: {1} feature(s) with NULL use {2} = {3:g}.</source>
        <translation>{0}: {1} kohdetta, joilla on NULL, käyttää arvoa {2} = {3:g}.</translation>
    </message>
    <message>
        <location filename="../algorithms/input_checks.py" line="51"/>
        <source>point</source>
        <translation>piste</translation>
    </message>
    <message>
        <location filename="../algorithms/input_checks.py" line="51"/>
        <source>line</source>
        <translation>viiva</translation>
    </message>
    <message>
        <location filename="../algorithms/input_checks.py" line="51"/>
        <source>polygon</source>
        <translation>alue</translation>
    </message>
    <message>
        <location filename="../algorithms/input_checks.py" line="82"/>
        <source> or </source>
        <translation> tai </translation>
    </message>
    <message>
        <location filename="../algorithms/input_checks.py" line="85"/>
        <source>{0}: the layer has no geometries; give a {1} layer.</source>
        <translation>{0}: tasossa ei ole geometrioita; anna taso, jonka geometriatyyppi on {1}.</translation>
    </message>
    <message>
        <location filename="../algorithms/input_checks.py" line="87"/>
        <source>{0}: the layer has {1} geometries; give a {2} layer.</source>
        <translation>{0}: tason geometriatyyppi on {1}; anna taso, jonka geometriatyyppi on {2}.</translation>
    </message>
    <message>
        <location filename="../algorithms/input_checks.py" line="110"/>
        <source>{0}: {1} has no field '{2}' (fields: {3}).</source>
        <translation>{0}: tasossa {1} ei ole kenttää '{2}' (kentät: {3}).</translation>
    </message>
    <message>
        <location filename="../algorithms/input_checks.py" line="113"/>
        <source>{0}: the field '{1}' of {2} is not numeric ({3}).</source>
        <translation>{0}: tason {2} kenttä '{1}' ei ole numeerinen ({3}).</translation>
    </message>
    <message>
        <location filename="../algorithms/input_checks.py" line="134"/>
        <source>{0}: the expression '{1}' cannot be read: {2}</source>
        <translation>{0}: lauseketta '{1}' ei voi lukea: {2}</translation>
    </message>
    <message>
        <location filename="../algorithms/input_checks.py" line="144"/>
        <source>{0}: the expression '{1}' uses {2}, which {3} does not have (fields: {4}).</source>
        <translation>{0}: lauseke '{1}' käyttää kenttää {2}, jota tasossa {3} ei ole (kentät: {4}).</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="55"/>
        <source>Tractor's own (tare) mass M_T [kg]</source>
        <translation>Traktorin oma massa (tyhjäpaino) M_T [kg]</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="56"/>
        <source>Load mass M_L [kg] (load-bearing machines)</source>
        <translation>Kuorman massa M_L [kg] (kuormaa kantavat koneet)</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="57"/>
        <source>Bogie mass M_B [kg]</source>
        <translation>Telin massa M_B [kg]</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="59"/>
        <source>Wheels per axle (bogie) n_w</source>
        <translation>Pyöriä akselilla (telissä) n_w</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="61"/>
        <location filename="../algorithms/sensitivity.py" line="62"/>
        <source>Tyre breadth b [m]</source>
        <translation>Renkaan leveys b [m]</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="63"/>
        <location filename="../algorithms/sensitivity.py" line="63"/>
        <source>Tyre diameter d [m]</source>
        <translation>Renkaan halkaisija d [m]</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="68"/>
        <source>Tyre inflation pressure p_i [kPa]</source>
        <translation>Renkaan täyttöpaine p_i [kPa]</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="70"/>
        <source>Engine power (as rated) [kW]</source>
        <translation>Moottorin teho (nimellinen) [kW]</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="72"/>
        <source>Wheels on the rear bogie, if different</source>
        <translation>Pyöriä takatelissä, jos eri määrä</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="74"/>
        <source>Machine width w [m]</source>
        <translation>Koneen leveys w [m]</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="75"/>
        <source>Machine height h [m]</source>
        <translation>Koneen korkeus h [m]</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="76"/>
        <source>Machine length l [m]</source>
        <translation>Koneen pituus l [m]</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="77"/>
        <source>Ground clearance (highest obstacle) [m]</source>
        <translation>Maavara (korkein ylitettävä este) [m]</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="79"/>
        <source>Top speed off road [m/s]</source>
        <translation>Suurin nopeus maastossa [m/s]</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="97"/>
        <source>Machine preset (empty: the machine of the RESISTANCE raster)</source>
        <translation>Konevalmiste (tyhjä: RESISTANCE-rasterin kone)</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="100"/>
        <source>Machine preset</source>
        <translation>Konemalli</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="106"/>
        <source>Machine file (JSON, replaces the preset)</source>
        <translation>Konetiedosto (JSON, korvaa konemallin)</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="112"/>
        <source>Machine type</source>
        <translation>Konetyyppi</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="126"/>
        <source>Engine power norm (DIN ×0.55, SAE ×0.50)</source>
        <translation>Moottoritehon normi (DIN ×0,55, SAE ×0,50)</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="139"/>
        <source>&lt;h3&gt;Machine&lt;/h3&gt;&lt;p&gt;Pick a &lt;b&gt;preset&lt;/b&gt;, or a &lt;b&gt;machine file&lt;/b&gt; (JSON written by &lt;i&gt;Machine report&lt;/i&gt;), then override any value: masses M_T, M_L, M_B in kg (wheel loads, eq 2.1–2.3); wheels per bogie n_w (eq 2.1–2.2); tyre breadth b and diameter d in m (deflection, contact pressure and area, eq 2.5–2.10; sinkage, eq 3.19; snow limit, §3.2.1); inflation pressure p_i in kPa (eq 2.5); engine power in kW with its norm (DIN ×0.55, SAE ×0.50 gives P_net, §2.1.5; power check, eq 2.11); width and height in m (passages, §2.1.3); ground clearance in m (obstacles, §3.1.2); top speed in m/s. Values left empty come from the preset or file. Tyre, pressure and wheel values apply to both bogies; WHEELS_REAR sets the rear bogie alone. An unloaded machine (harvester) carries no load.&lt;/p&gt;&lt;p&gt;Presets:&lt;br&gt;{0}&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Kone&lt;/h3&gt;&lt;p&gt;Valitse &lt;b&gt;konemalli&lt;/b&gt; tai &lt;b&gt;konetiedosto&lt;/b&gt; (JSON, jonka &lt;i&gt;Koneraportti&lt;/i&gt; kirjoittaa) ja muuta tarvittaessa mitä tahansa arvoa: massat M_T, M_L, M_B kg (pyöräkuormat, kaavat 2.1–2.3); pyöriä telissä n_w (kaavat 2.1–2.2); renkaan leveys b ja halkaisija d m (painuma, kosketuspaine ja -pinta-ala, kaavat 2.5–2.10; uppouma, kaava 3.19; lumiraja, §3.2.1); täyttöpaine p_i kPa (kaava 2.5); moottorin teho kW ja sen normi (DIN ×0,55, SAE ×0,50 antaa P_net:n, §2.1.5; tehoehto, kaava 2.11); leveys ja korkeus m (läpikulut, §2.1.3); maavara m (esteet, §3.1.2); suurin nopeus m/s. Tyhjiksi jätetyt arvot tulevat konemallista tai tiedostosta. Rengas-, paine- ja pyöräarvot koskevat molempia telejä; WHEELS_REAR asettaa vain takatelin. Kuormaamaton kone (hakkuukone) ei kanna kuormaa.&lt;/p&gt;&lt;p&gt;Konemallit:&lt;br&gt;{0}&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="161"/>
        <source>{0} = {1:g} is outside the accepted range ({2} {3:g} and ≤ {4:g}).</source>
        <translation>{0} = {1:g} on sallitun välin ({2} {3:g} ja ≤ {4:g}) ulkopuolella.</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="164"/>
        <source>{0} must be a whole number of wheels, got {1}.</source>
        <translation>{0}: pyörien määrän on oltava kokonaisluku, annettu {1}.</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="166"/>
        <source>Machine field '{0}' must be a finite number, got {1}.</source>
        <translation>Konekentän '{0}' on oltava äärellinen luku, annettu {1}.</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="168"/>
        <source>{0} = {1:g} kPa gives a tyre deflection of {2:.3g} m (eq 2.5, wheel load {3:.3g} kN), not below the tyre radius {4:g} m: the pressure is far too low (typical 150–450 kPa) or the wheel load too high.</source>
        <translation>{0} = {1:g} kPa antaa renkaan painumaksi {2:.3g} m (kaava 2.5, pyöräkuorma {3:.3g} kN), mikä ei ole renkaan sädettä {4:g} m pienempi: paine on aivan liian pieni (tavallisesti 150–450 kPa) tai pyöräkuorma liian suuri.</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="172"/>
        <source>{0} ({1:g} m) must be smaller than {2} ({3:g} m).</source>
        <translation>{0} ({1:g} m) on oltava pienempi kuin {2} ({3:g} m).</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="175"/>
        <source>Total mass {0:g} kg exceeds {1:g} kg (200 t).</source>
        <translation>Kokonaismassa {0:g} kg ylittää {1:g} kg (200 t).</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="177"/>
        <source>{0} must be one of {1}, got '{2}'.</source>
        <translation>{0} on oltava jokin seuraavista: {1}; annettu '{2}'.</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="179"/>
        <source>Unknown machine field(s): {0}. Known fields: {1}.</source>
        <translation>Tuntemattomat konekentät: {0}. Tunnetut kentät: {1}.</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="181"/>
        <source>Machine field '{0}' must be a number, got {1!r}.</source>
        <translation>Konekentän '{0}' on oltava luku, annettu {1!r}.</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="183"/>
        <source>Machine field '{0}' must be text, got {1!r}.</source>
        <translation>Konekentän '{0}' on oltava tekstiä, annettu {1!r}.</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="185"/>
        <source>The machine file is not valid JSON: {0} at line {1}.</source>
        <translation>Konetiedosto ei ole kelvollista JSONia: {0} rivillä {1}.</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="187"/>
        <source>Cannot read the machine file '{0}': {1}.</source>
        <translation>Konetiedostoa '{0}' ei voi lukea: {1}.</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="208"/>
        <location filename="../algorithms/pipeline.py" line="378"/>
        <location filename="../algorithms/route_common.py" line="147"/>
        <location filename="../algorithms/route_common.py" line="156"/>
        <location filename="../algorithms/route_common.py" line="227"/>
        <location filename="../algorithms/route_explain.py" line="150"/>
        <location filename="../algorithms/soil_params.py" line="154"/>
        <source>{0}: {1}</source>
        <translation>{0}: {1}</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="224"/>
        <source>Machine preset '{0}' is unknown. Choose one of: {1}.</source>
        <translation>Konemallia '{0}' ei tunneta. Valitse jokin näistä: {1}.</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="274"/>
        <source>&lt;p&gt;&lt;b&gt;Machine of the route&lt;/b&gt;: with no machine set (PRESET empty, no MACHINE_FILE, no value overridden) the route uses the machine the cost surface was computed for, stored in the RESISTANCE raster (metadata item TM_MACHINE); a raster without it falls back to the first preset, {0}. A machine that is set is used as given; when it differs from the raster's machine the log warns and names the differing fields.&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Reitin kone&lt;/b&gt;: jos konetta ei ole annettu (PRESET tyhjä, ei MACHINE_FILE-tiedostoa, ei yhtään muutettua arvoa), reitti käyttää konetta, jolle kustannuspinta laskettiin ja joka on tallennettu RESISTANCE-rasteriin (metatieto TM_MACHINE); rasterille, jossa sitä ei ole, käytetään ensimmäistä valmistetta, {0}. Annettua konetta käytetään sellaisenaan; jos se poikkeaa rasterin koneesta, loki varoittaa ja nimeää poikkeavat kentät.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="296"/>
        <source>{0}: the machine stored in the raster (TM_MACHINE) cannot be read ({1}); it is ignored.</source>
        <translation>{0}: rasteriin tallennettua konetta (TM_MACHINE) ei voi lukea ({1}); se jätetään huomiotta.</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="300"/>
        <source>Machine: {0}, stored in {1} by the cost surface (TM_MACHINE).</source>
        <translation>Kone: {0}, jonka kustannuspinta tallensi rasteriin {1} (TM_MACHINE).</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="304"/>
        <source>Machine: {0}, the default preset; {1} stores no machine (TM_MACHINE). Set PRESET or MACHINE_FILE to choose one.</source>
        <translation>Kone: {0}, oletusvalmiste; {1} ei sisällä konetta (TM_MACHINE). Valitse kone PRESET- tai MACHINE_FILE-parametrilla.</translation>
    </message>
    <message>
        <location filename="../algorithms/machine_params.py" line="311"/>
        <source>The machine set here ({0}) differs from the one {1} was computed for ({2}) in: {3}. The machine set here is used.</source>
        <translation>Tässä annettu kone ({0}) poikkeaa koneesta, jolle {1} laskettiin ({2}), kentissä: {3}. Käytetään tässä annettua konetta.</translation>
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
        <location filename="../algorithms/machinereport.py" line="49"/>
        <location filename="../algorithms/machinereport.py" line="66"/>
        <location filename="../algorithms/machinereport.py" line="125"/>
        <source>Machine report</source>
        <translation>Koneraportti</translation>
    </message>
    <message>
        <location filename="../algorithms/machinereport.py" line="52"/>
        <source>&lt;p&gt;Computes the paper's Machine object for a forest machine: wheel loads of the front and rear bogie (eq 2.1–2.4, kN), tyre deflection (2.5, m), contact pressure (2.6, kPa), contact area, length and equivalent radius (2.8–2.10) per bogie, the usable net engine power (§2.1.5, kW) and the largest resistance that still passes the 0.1 m/s power check (eq 2.11).&lt;/p&gt;&lt;p&gt;Outputs are numbers (usable in the graphical modeller and by &lt;code&gt;qgis_process --json&lt;/code&gt;), an HTML report, and optionally a machine JSON file that other algorithms accept as &lt;b&gt;Machine file&lt;/b&gt;.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Laskee mallin Kone-olion metsäkoneelle: etu- ja takatelin pyöräkuormat (kaavat 2.1–2.4, kN), renkaan painuman (2.5, m), kosketuspaineen (2.6, kPa), kosketuspinta-alan, -pituuden ja ekvivalentin kosketussäteen (2.8–2.10) teleittäin, käytettävissä olevan nettotehon (§2.1.5, kW) ja suurimman kulkuvastuksen, jolla 0,1 m/s:n tehoehto vielä täyttyy (kaava 2.11).&lt;/p&gt;&lt;p&gt;Tulokset ovat lukuja (käytettävissä graafisessa mallintajassa ja komennolla &lt;code&gt;qgis_process --json&lt;/code&gt;), HTML-raportti ja valinnaisesti koneen JSON-tiedosto, jonka muut algoritmit hyväksyvät &lt;b&gt;konetiedostona&lt;/b&gt;.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../algorithms/machinereport.py" line="72"/>
        <source>Machine file (JSON)</source>
        <translation>Konetiedosto (JSON)</translation>
    </message>
    <message>
        <location filename="../algorithms/machinereport.py" line="72"/>
        <source>JSON files (*.json)</source>
        <translation>JSON-tiedostot (*.json)</translation>
    </message>
    <message>
        <location filename="../algorithms/machinereport.py" line="92"/>
        <source>Power check (eq 2.11): moves with total resistance above {0:.0f} kN are impossible.</source>
        <translation>Tehoehto (kaava 2.11): siirtymät, joiden kokonaisvastus ylittää {0:.0f} kN, ovat mahdottomia.</translation>
    </message>
    <message>
        <location filename="../algorithms/machinereport.py" line="127"/>
        <source>Quantity</source>
        <translation>Suure</translation>
    </message>
    <message>
        <location filename="../algorithms/machinereport.py" line="128"/>
        <location filename="../algorithms/sensitivity.py" line="315"/>
        <source>Value</source>
        <translation>Arvo</translation>
    </message>
    <message>
        <location filename="../algorithms/machinereport.py" line="129"/>
        <source>Unit</source>
        <translation>Yksikkö</translation>
    </message>
    <message>
        <location filename="../algorithms/machinereport.py" line="130"/>
        <source>Equation</source>
        <translation>Kaava</translation>
    </message>
    <message>
        <location filename="../algorithms/machinereport.py" line="133"/>
        <source>Power check (eq 2.11): P_net / F_T ≥ 0.1 m/s holds for total resistance up to {0:.0f} kN.</source>
        <translation>Tehoehto (kaava 2.11): P_net / F_T ≥ 0,1 m/s täyttyy, kun kokonaisvastus on enintään {0:.0f} kN.</translation>
    </message>
    <message>
        <location filename="../algorithms/machinereport.py" line="136"/>
        <source>Machine inputs</source>
        <translation>Koneen lähtötiedot</translation>
    </message>
    <message>
        <location filename="../algorithms/optimalroute.py" line="61"/>
        <source>Accumulated cost to the nearest end</source>
        <translation>Kertynyt kustannus lähimpään loppupisteeseen</translation>
    </message>
    <message>
        <location filename="../algorithms/optimalroute.py" line="64"/>
        <source>Backlink (direction of the first move)</source>
        <translation>Paluulinkki (ensimmäisen siirtymän suunta)</translation>
    </message>
    <message>
        <location filename="../algorithms/optimalroute.py" line="65"/>
        <source>Backlink (direction code)</source>
        <translation>Paluulinkki (suuntakoodi)</translation>
    </message>
    <message>
        <location filename="../algorithms/optimalroute.py" line="89"/>
        <source>route,least cost,optimal route,off-road,cost distance,anisotropic,r.walk,forwarder,harvester</source>
        <translation>reitti,edullisin reitti,optimaalinen reitti,maastoajo,kustannusetäisyys,suunnasta riippuva,kuormatraktori,hakkuukone,route,least cost,optimal route,off-road,cost distance,anisotropic,r.walk,forwarder,harvester</translation>
    </message>
    <message>
        <location filename="../algorithms/optimalroute.py" line="96"/>
        <source>Optimal off-road route</source>
        <translation>Optimaalinen maastoreitti</translation>
    </message>
    <message>
        <location filename="../algorithms/optimalroute.py" line="99"/>
        <source>&lt;p&gt;The cheapest route of the machine across the terrain (§7): every move to one of the 8 neighbours (or 16 with knight moves) is priced in its direction of travel. For a move a→b: surface distance &lt;b&gt;s = √(h² + Δz²)&lt;/b&gt; [m]; along-move slope α → slope resistance &lt;b&gt;F_G = μ_G(α)·W&lt;/b&gt; (table 3.1, gentle downhill expulsive) [kN]; &lt;b&gt;F = F_G + ½(F_b(a) + F_b(b))&lt;/b&gt;, at least F_min = 0.015·W (paved road) [kN]; &lt;b&gt;energy = s·F&lt;/b&gt; [kJ] or &lt;b&gt;time = s / v&lt;/b&gt; [s] with v = min(v_max, v_terrain, P_net/F) [m/s], v_terrain the driving speed the terrain allows (slower uphill, downhill and on soft ground, loaded slower than empty; docs/model.md); both multiplied by the mean coefficient of disadvantage of a and b (≥ 0.1).&lt;/p&gt;&lt;p&gt;&lt;b&gt;No-go moves&lt;/b&gt;: a lateral inclination across the move above the limit (default 8.5°) at a or at b; P_net/F below 0.1 m/s (eq 2.11); a no-go cell (resistance nodata, DEM nodata, forbidden disadvantage) at a, at b, or — for diagonal and knight moves — in a cell the move passes, so a forbidden line is never jumped.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Inputs&lt;/b&gt;: DEM in a projected CRS (metres; a geographic DEM is refused); RESISTANCE = the Cost surface output F_b [kN], nodata = no-go; optional DISADVANTAGE raster (Cost surface diagnostic, nodata = forbidden). Rasters are aligned to the DEM grid with GDAL (nearest). Start and end points in any CRS are reprojected.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Routes&lt;/b&gt;: each start gets the cheapest route to any end (one exact search from all ends over the reversed moves), or with &lt;i&gt;route to every end&lt;/i&gt; one route per start and end. OUTPUT_ROUTES attributes: start_id, end_id (feature ids), cost (kJ or s, with disadvantage), length_m (horizontal), surface_length_m, energy_kj (Σ s·F), time_s (Σ s/v), max_slope_deg (largest |α|), max_lateral_deg, mean_speed_m_s (surface length / time), status (ok/error) and message (why a start has no route: outside the DEM, on nodata, in a no-go cell, or no route possible).&lt;/p&gt;&lt;p&gt;&lt;b&gt;Rasters&lt;/b&gt; (optional, off by default: without them one start and one end are routed with a fast search in a window around the two points): OUTPUT_ACCUMULATED = cost of the cheapest route from each cell to the nearest end (nodata where no route); OUTPUT_BACKLINK = direction code of the first move of that route (0 E, 1 NE, 2 N, 3 NW, 4 W, 5 SW, 6 S, 7 SE; knight moves 8 ENE, 9 NNE, 10 NNW, 11 WNW, 12 WSW, 13 SSW, 14 SSE, 15 ESE; −1 at the ends and where no route).&lt;/p&gt;</source>
        <translation>&lt;p&gt;Koneen edullisin reitti maaston poikki (§7): jokainen siirtymä yhteen 8 naapurista (tai 16:sta ratsun siirroin) hinnoitellaan ajosuunnassaan. Siirtymälle a→b: pintamatka &lt;b&gt;s = √(h² + Δz²)&lt;/b&gt; [m]; kaltevuus siirtymän suunnassa α → kaltevuusvastus &lt;b&gt;F_G = μ_G(α)·W&lt;/b&gt; (taulukko 3.1, loiva alamäki työntää) [kN]; &lt;b&gt;F = F_G + ½(F_b(a) + F_b(b))&lt;/b&gt;, vähintään F_min = 0,015·W (päällystetty tie) [kN]; &lt;b&gt;energia = s·F&lt;/b&gt; [kJ] tai &lt;b&gt;aika = s / v&lt;/b&gt; [s], missä v = min(v_max, v_terrain, P_net/F) [m/s], v_terrain maaston sallima ajonopeus (hitaampi ylä- ja alamäessä ja pehmeällä maalla, kuormattuna hitaampi kuin tyhjänä; docs/model.md); molemmat kerrotaan a:n ja b:n haittakertoimien keskiarvolla (≥ 0,1).&lt;/p&gt;&lt;p&gt;&lt;b&gt;Ajokelvottomat siirtymät&lt;/b&gt;: sivukaltevuus siirtymän poikki yli rajan (oletus 8,5°) a:ssa tai b:ssä; P_net/F alle 0,1 m/s (kaava 2.11); ajokelvoton solu (kulkuvastus nodata, korkeusmalli nodata, kielletty haitta) a:ssa, b:ssä tai — vino- ja ratsusiirroilla — solussa, jonka kautta siirtymä kulkee, joten kiellettyä viivaa ei koskaan ylitetä hypäten.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Syötteet&lt;/b&gt;: korkeusmalli tasokoordinaatistossa (metrit; maantieteellinen korkeusmalli hylätään); RESISTANCE = Kustannuspinnan tulos F_b [kN], nodata = ajokelvoton; valinnainen DISADVANTAGE-rasteri (Kustannuspinnan diagnostiikka, nodata = kielletty). Rasterit sovitetaan korkeusmallin hilaan GDALilla (lähin naapuri). Minkä tahansa koordinaattijärjestelmän lähtö- ja loppupisteet projisoidaan.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Reitit&lt;/b&gt;: jokainen lähtöpiste saa edullisimman reitin mihin tahansa loppupisteeseen (yksi tarkka haku kaikista loppupisteistä käännettyjä siirtymiä pitkin), tai valinnalla &lt;i&gt;reitti jokaiseen loppupisteeseen&lt;/i&gt; yhden reitin jokaista lähtö- ja loppupistettä kohti. OUTPUT_ROUTES-ominaisuustiedot: start_id, end_id (kohteiden id:t), cost (kJ tai s, haitta mukana), length_m (vaakapituus), surface_length_m, energy_kj (Σ s·F), time_s (Σ s/v), max_slope_deg (suurin |α|), max_lateral_deg, mean_speed_m_s (pintapituus / aika), status (ok/error) ja message (miksi lähtöpisteellä ei ole reittiä: korkeusmallin ulkopuolella, nodata-solussa, ajokelvottomassa solussa tai reitti mahdoton).&lt;/p&gt;&lt;p&gt;&lt;b&gt;Rasterit&lt;/b&gt; (valinnaiset, oletuksena pois: ilman niitä yksi lähtö- ja loppupiste reititetään nopealla haulla pisteiden ympärille rajatussa ikkunassa): OUTPUT_ACCUMULATED = kunkin solun edullisimman reitin kustannus lähimpään loppupisteeseen (nodata, jos reittiä ei ole); OUTPUT_BACKLINK = reitin ensimmäisen siirtymän suuntakoodi (0 E, 1 NE, 2 N, 3 NW, 4 W, 5 SW, 6 S, 7 SE; ratsun siirrot 8 ENE, 9 NNE, 10 NNW, 11 WNW, 12 WSW, 13 SSW, 14 SSE, 15 ESE; −1 loppupisteissä ja missä reittiä ei ole).&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../algorithms/optimalroute.py" line="136"/>
        <source>Start points</source>
        <translation>Lähtöpisteet</translation>
    </message>
    <message>
        <location filename="../algorithms/optimalroute.py" line="138"/>
        <source>End points</source>
        <translation>Loppupisteet</translation>
    </message>
    <message>
        <location filename="../algorithms/optimalroute.py" line="141"/>
        <source>Coefficient of disadvantage raster (nodata = forbidden)</source>
        <translation>Haittakerroinrasteri (nodata = kielletty)</translation>
    </message>
    <message>
        <location filename="../algorithms/optimalroute.py" line="144"/>
        <source>Route from every start to every end (else: to the cheapest end)</source>
        <translation>Reitti jokaisesta lähtöpisteestä jokaiseen loppupisteeseen (muuten: edullisimpaan loppupisteeseen)</translation>
    </message>
    <message>
        <location filename="../algorithms/optimalroute.py" line="146"/>
        <source>Alternative routes per route (0 = none)</source>
        <translation>Vaihtoehtoisia reittejä reittiä kohden (0 = ei yhtään)</translation>
    </message>
    <message>
        <location filename="../algorithms/optimalroute.py" line="148"/>
        <source>Optimal routes</source>
        <translation>Optimaaliset reitit</translation>
    </message>
    <message>
        <location filename="../algorithms/optimalroute.py" line="177"/>
        <location filename="../algorithms/standstoroad.py" line="214"/>
        <source>Reading the DEM and the resistance</source>
        <translation>Korkeusmallin ja vastuksen luku</translation>
    </message>
    <message>
        <location filename="../algorithms/optimalroute.py" line="180"/>
        <source>Grid: {0} × {1} cells of {2:g} × {3:g} m; W = {4:.1f} kN, P_net = {5:.1f} kW, F_min = {6:.2f} kN.</source>
        <translation>Hila: {0} × {1} solua, solukoko {2:g} × {3:g} m; W = {4:.1f} kN, P_net = {5:.1f} kW, F_min = {6:.2f} kN.</translation>
    </message>
    <message>
        <location filename="../algorithms/optimalroute.py" line="203"/>
        <source>Start and end points on the grid</source>
        <translation>Alku- ja loppupisteet hilaan</translation>
    </message>
    <message>
        <location filename="../algorithms/optimalroute.py" line="207"/>
        <location filename="../algorithms/optimalroute.py" line="402"/>
        <location filename="../algorithms/optimalroute.py" line="413"/>
        <source>end {0} is {1}</source>
        <translation>loppupiste {0}: {1}</translation>
    </message>
    <message>
        <location filename="../algorithms/optimalroute.py" line="209"/>
        <source>Searching the cheapest routes</source>
        <translation>Edullisimpien reittien haku</translation>
    </message>
    <message>
        <location filename="../algorithms/optimalroute.py" line="228"/>
        <source>Searching the alternative routes</source>
        <translation>Vaihtoehtoisten reittien haku</translation>
    </message>
    <message>
        <location filename="../algorithms/optimalroute.py" line="230"/>
        <source>Writing the routes</source>
        <translation>Reittien kirjoitus</translation>
    </message>
    <message>
        <location filename="../algorithms/optimalroute.py" line="234"/>
        <source>Writing the route segments</source>
        <translation>Reittiosuuksien kirjoitus</translation>
    </message>
    <message>
        <location filename="../algorithms/optimalroute.py" line="242"/>
        <source>Searching the corridor</source>
        <translation>Käytävän haku</translation>
    </message>
    <message>
        <location filename="../algorithms/optimalroute.py" line="245"/>
        <source>Writing the accumulated cost and backlink rasters</source>
        <translation>Kertyneen kustannuksen ja suuntarasterin kirjoitus</translation>
    </message>
    <message>
        <location filename="../algorithms/optimalroute.py" line="281"/>
        <source>{0}: the point layer could not be read.</source>
        <translation>{0}: pistetasoa ei voitu lukea.</translation>
    </message>
    <message>
        <location filename="../algorithms/optimalroute.py" line="283"/>
        <source>start</source>
        <translation>lähtöpiste</translation>
    </message>
    <message>
        <location filename="../algorithms/optimalroute.py" line="283"/>
        <source>end</source>
        <translation>loppupiste</translation>
    </message>
    <message>
        <location filename="../algorithms/optimalroute.py" line="288"/>
        <source>{0} {1} has no geometry</source>
        <translation>{0} {1}: ei geometriaa</translation>
    </message>
    <message>
        <location filename="../algorithms/optimalroute.py" line="292"/>
        <source>{0} {1} cannot be reprojected to the DEM CRS: {2}</source>
        <translation>{0} {1}: ei voi projisoida korkeusmallin koordinaattijärjestelmään: {2}</translation>
    </message>
    <message>
        <location filename="../algorithms/optimalroute.py" line="297"/>
        <source>{0} {1} is a multipoint: its first point is used.</source>
        <translation>{0} {1} on monipiste: käytetään sen ensimmäistä pistettä.</translation>
    </message>
    <message>
        <location filename="../algorithms/optimalroute.py" line="302"/>
        <source>{0} {1} is outside the DEM</source>
        <translation>{0} {1} on korkeusmallin ulkopuolella</translation>
    </message>
    <message>
        <location filename="../algorithms/optimalroute.py" line="304"/>
        <source>{0}: the layer has no features.</source>
        <translation>{0}: tasolla ei ole kohteita.</translation>
    </message>
    <message>
        <location filename="../algorithms/optimalroute.py" line="342"/>
        <source>{0} of {1} routes found.</source>
        <translation>{0}/{1} reittiä löytyi.</translation>
    </message>
    <message>
        <location filename="../algorithms/optimalroute.py" line="404"/>
        <source>no usable end point: {0}</source>
        <translation>ei käyttökelpoista loppupistettä: {0}</translation>
    </message>
    <message>
        <location filename="../algorithms/optimalroute.py" line="408"/>
        <source>no route possible from start {0} to any end</source>
        <translation>reitti lähtöpisteestä {0} mihinkään loppupisteeseen ei ole mahdollinen</translation>
    </message>
    <message>
        <location filename="../algorithms/optimalroute.py" line="409"/>
        <source>no route possible from start {0} to end {1}</source>
        <translation>reitti lähtöpisteestä {0} loppupisteeseen {1} ei ole mahdollinen</translation>
    </message>
    <message>
        <location filename="../algorithms/optimalroute.py" line="412"/>
        <source>start {0} is {1}</source>
        <translation>lähtöpiste {0}: {1}</translation>
    </message>
    <message>
        <location filename="../algorithms/pipeline.py" line="166"/>
        <source>{0}: {1:.2f} s</source>
        <translation>{0}: {1:.2f} s</translation>
    </message>
    <message>
        <location filename="../algorithms/pipeline.py" line="237"/>
        <source>{0}: '{1}' cannot be written as .{2}; this output is written as {3}. Give a file name ending in .{4}.</source>
        <translation>{0}: '{1}' ei voi kirjoittaa muodossa .{2}; tämä tulos kirjoitetaan muodossa {3}. Anna tiedostonimi, jonka pääte on .{4}.</translation>
    </message>
    <message>
        <location filename="../algorithms/pipeline.py" line="241"/>
        <source>{0}: '{1}' is a folder; give a file name.</source>
        <translation>{0}: '{1}' on kansio; anna tiedostonimi.</translation>
    </message>
    <message>
        <location filename="../algorithms/pipeline.py" line="247"/>
        <source>{0}: cannot write '{1}': the folder {2} is not writable. Choose another folder.</source>
        <translation>{0}: tiedostoa '{1}' ei voi kirjoittaa: kansioon {2} ei voi kirjoittaa. Valitse toinen kansio.</translation>
    </message>
    <message>
        <location filename="../algorithms/pipeline.py" line="359"/>
        <source>Canceled: no output written.</source>
        <translation>Keskeytetty: tuloksia ei kirjoitettu.</translation>
    </message>
    <message>
        <location filename="../algorithms/pipeline.py" line="377"/>
        <source>{0} (item {1})</source>
        <translation>{0} (kohta {1})</translation>
    </message>
    <message>
        <location filename="../algorithms/pipeline.py" line="385"/>
        <source>{0} is outside the accepted range ({1} … {2}).</source>
        <translation>{0} on sallitun välin ({1} … {2}) ulkopuolella.</translation>
    </message>
    <message>
        <location filename="../algorithms/pipeline.py" line="387"/>
        <source>{0} is not a finite number.</source>
        <translation>{0} ei ole äärellinen luku.</translation>
    </message>
    <message>
        <location filename="../algorithms/pipeline.py" line="389"/>
        <source>{0} is not a whole number.</source>
        <translation>{0} ei ole kokonaisluku.</translation>
    </message>
    <message>
        <location filename="../algorithms/pipeline.py" line="391"/>
        <source>code(s) {0} are not known.</source>
        <translation>koodeja {0} ei tunneta.</translation>
    </message>
    <message>
        <location filename="../algorithms/route_common.py" line="71"/>
        <source>Horizontal resistance F_b [kN] (Cost surface output; nodata = no-go)</source>
        <translation>Vaakasuora kulkuvastus F_b [kN] (Kustannuspinnan tulos; nodata = ajokelvoton)</translation>
    </message>
    <message>
        <location filename="../algorithms/route_common.py" line="77"/>
        <source>Probability of no-go P (Trafficability risk output, 0–1; nodata = no-go)</source>
        <translation>Kulkukelvottomuuden todennäköisyys P (Kulkukelpoisuusriski-tulos, 0–1; nodata = ei kuljettava)</translation>
    </message>
    <message>
        <location filename="../algorithms/route_common.py" line="79"/>
        <source>Highest P(no-go) a route may enter (with P_NOGO)</source>
        <translation>Suurin P(ei kuljettava), jolle reitti saa mennä (P_NOGO:n kanssa)</translation>
    </message>
    <message>
        <location filename="../algorithms/route_common.py" line="85"/>
        <source>&lt;p&gt;&lt;b&gt;Risk&lt;/b&gt;: with P_NOGO (the Trafficability risk output, 0–1) every cell whose probability of no-go is above MAX_P_NOGO (default 0.1), or nodata, is no-go: the routes keep to cells where the go is sure enough. The routes' attribute max_p_nogo is the largest P(no-go) on the route (empty without P_NOGO).&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Riski&lt;/b&gt;: kun P_NOGO (Kulkukelpoisuusriski-algoritmin tulos, 0–1) on annettu, jokainen solu, jonka kulkukelvottomuuden todennäköisyys on yli MAX_P_NOGO:n (oletus 0.1) tai joka on nodata, on kulkukelvoton: reitit pysyvät soluissa, joissa kulkukelpoisuus on riittävän varma. Reittien ominaisuus max_p_nogo on reitin suurin P(ei kuljettava) (tyhjä ilman P_NOGO:a).&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../algorithms/route_common.py" line="93"/>
        <source>Moves: 8 neighbours or 16 (with knight moves)</source>
        <translation>Siirtymät: 8 naapuria tai 16 (ratsun siirrot mukana)</translation>
    </message>
    <message>
        <location filename="../algorithms/route_common.py" line="97"/>
        <source>Cost to minimise: energy (kJ) or time (s)</source>
        <translation>Minimoitava kustannus: energia (kJ) tai aika (s)</translation>
    </message>
    <message>
        <location filename="../algorithms/route_common.py" line="102"/>
        <source>Lateral inclination limit [°] (§3.1.1)</source>
        <translation>Sivukaltevuuden raja [°] (§3.1.1)</translation>
    </message>
    <message>
        <location filename="../algorithms/route_common.py" line="188"/>
        <source>a horizontal resistance F_b is ≥ 0 kN (use the cost surface's OUTPUT_RESISTANCE)</source>
        <translation>vaakasuora vastus F_b on ≥ 0 kN (käytä kustannuspinnan tulosta OUTPUT_RESISTANCE)</translation>
    </message>
    <message>
        <location filename="../algorithms/route_common.py" line="191"/>
        <source>RESISTANCE has no passable cell: every cell is no-go or nodata. Look at the cost surface's reason raster (OUTPUT_REASON) to see which limit fails (e.g. snow too deep).</source>
        <translation>RESISTANCE-rasterissa ei ole yhtään kuljettavaa solua: jokainen solu on kulkukelvoton tai vailla arvoa. Katso kustannuspinnan syyrasterista (OUTPUT_REASON), mikä raja ylittyy (esim. liian syvä lumi).</translation>
    </message>
    <message>
        <location filename="../algorithms/route_common.py" line="198"/>
        <source>a coefficient of disadvantage is 0 … ∞</source>
        <translation>haittakerroin on 0 … ∞</translation>
    </message>
    <message>
        <location filename="../algorithms/route_common.py" line="299"/>
        <source>{0}: a probability of no-go is 0 … 1; the raster has values from {1:g} to {2:g}.</source>
        <translation>{0}: kulkukelvottomuuden todennäköisyys on 0 … 1; rasterin arvot ovat {1:g} … {2:g}.</translation>
    </message>
    <message>
        <location filename="../algorithms/route_common.py" line="318"/>
        <source>{0}: {1} cell(s) are negative (lowest {2:g}); {3}. Set them to nodata (no-go) or fix the raster.</source>
        <translation>{0}: {1} solua on negatiivisia (pienin {2:g}); {3}. Aseta ne arvottomiksi (kulkukelvoton) tai korjaa rasteri.</translation>
    </message>
    <message>
        <location filename="../algorithms/route_common.py" line="375"/>
        <source>outside the DEM</source>
        <translation>korkeusmallin ulkopuolella</translation>
    </message>
    <message>
        <location filename="../algorithms/route_common.py" line="376"/>
        <source>on DEM nodata</source>
        <translation>korkeusmallin nodata-solussa</translation>
    </message>
    <message>
        <location filename="../algorithms/route_common.py" line="377"/>
        <source>in a no-go cell of the resistance raster</source>
        <translation>kulkuvastusrasterin ajokelvottomassa solussa</translation>
    </message>
    <message>
        <location filename="../algorithms/route_common.py" line="378"/>
        <source>in a forbidden cell (coefficient of disadvantage infinite)</source>
        <translation>kielletyssä solussa (haittakerroin ääretön)</translation>
    </message>
    <message>
        <location filename="../algorithms/route_explain.py" line="48"/>
        <source>Corridor: cost of the best route through each cell / optimum</source>
        <translation>Käytävä: solun kautta kulkevan parhaan reitin kustannus / optimi</translation>
    </message>
    <message>
        <location filename="../algorithms/route_explain.py" line="49"/>
        <source>Corridor (cost / optimum)</source>
        <translation>Käytävä (kustannus / optimi)</translation>
    </message>
    <message>
        <location filename="../algorithms/route_explain.py" line="72"/>
        <source>Force components of F_b [kN] (Cost surface OUTPUT_COMPONENTS: bands rolling_kn, obstacle_kn, snow_kn)</source>
        <translation>F_b:n voimakomponentit [kN] (Kustannuspinnan OUTPUT_COMPONENTS: kanavat rolling_kn, obstacle_kn, snow_kn)</translation>
    </message>
    <message>
        <location filename="../algorithms/route_explain.py" line="75"/>
        <source>Route segments (stretches of similar terrain)</source>
        <translation>Reittiosuudet (samankaltaisen maaston osuudet)</translation>
    </message>
    <message>
        <location filename="../algorithms/route_explain.py" line="82"/>
        <source>Corridor: routes costing at most this much more than the optimum [%]</source>
        <translation>Käytävä: reitit, jotka maksavat enintään näin paljon optimia enemmän [%]</translation>
    </message>
    <message>
        <location filename="../algorithms/route_explain.py" line="87"/>
        <source>&lt;p&gt;&lt;b&gt;Alternatives&lt;/b&gt; (ALTERNATIVES = k &gt; 0): per route up to k further routes by iterative penalty: the coefficient of disadvantage of the cells of each candidate is doubled and the route searched again; a candidate is kept when at most half of its horizontal length runs between cells of the routes before it. OUTPUT_ROUTES then has route_id (1, 2, … in the layer's order), rank (0 = the optimum), extra_cost_pct (true, unpenalised cost over the optimum − 1, in %) and shared_fraction; these fields are also written with OUTPUT_SEGMENTS.&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Vaihtoehdot&lt;/b&gt; (ALTERNATIVES = k &gt; 0): kullekin reitille enintään k muuta reittiä toistuvalla sakotuksella: kunkin ehdokkaan solujen haittakerroin kaksinkertaistetaan ja reitti haetaan uudelleen; ehdokas hyväksytään, kun enintään puolet sen vaakapituudesta kulkee aiempien reittien solujen välillä. OUTPUT_ROUTES saa silloin kentät route_id (1, 2, … tason järjestyksessä), rank (0 = optimi), extra_cost_pct (todellinen, sakottamaton kustannus optimiin nähden − 1, %) ja shared_fraction; nämä kentät kirjoitetaan myös OUTPUT_SEGMENTS-tuloksen kanssa.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../algorithms/route_explain.py" line="97"/>
        <source>&lt;p&gt;&lt;b&gt;Segments&lt;/b&gt; (OUTPUT_SEGMENTS, optional): each route cut into stretches of one dominant force (the largest of |F_G|, rolling, obstacle and snow; without COMPONENTS: slope against F_b, called terrain) and one slope band (cut at −15°, −5°, 5°, 15°); stretches shorter than 50 m join the one before. Fields: route_id (the route's feature), from_m, to_m, length_m (horizontal), slope_deg (mean, signed), lateral_deg (largest), f_slope_kn, f_rolling_kn, f_obstacle_kn, f_snow_kn (means weighted by surface length; F_b split by the COMPONENTS raster of the cost surface, empty without it), f_total_kn = energy / surface length, energy_kj, time_s, speed_m_s, nearest_limit and limit_margin (1 − value / limit, the smallest on the stretch, 0 = at the limit) among lateral (inclination across the move), power (eq 2.11) and, with the cost surface's limit bands in COMPONENTS, bearing (1 − wheel load / safe wheel load), snow (1 − depth / depth limit) and obstacle (1 − obstacle height / ground clearance), dominant, floor_share (share of the length where the floor F_min binds: there f_total exceeds the sum of the forces, elsewhere it equals it), f_terrain_kn (F_b) and each limit's margin: lateral_margin, power_margin, bearing_margin, snow_margin, obstacle_margin (empty where unknown, e.g. a COMPONENTS raster with only the three force bands). The segments' energies and times add up to the route's.&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Osuudet&lt;/b&gt; (OUTPUT_SEGMENTS, valinnainen): kukin reitti jaettuna osuuksiin, joilla on yksi hallitseva voima (suurin arvoista |F_G|, vierintä, esteet ja lumi; ilman COMPONENTS-rasteria: kaltevuus F_b:tä vastaan, nimellä terrain) ja yksi kaltevuusluokka (rajat −15°, −5°, 5°, 15°); alle 50 m:n osuudet liitetään edelliseen. Kentät: route_id (reitin kohde), from_m, to_m, length_m (vaakasuora), slope_deg (keskiarvo, etumerkillinen), lateral_deg (suurin), f_slope_kn, f_rolling_kn, f_obstacle_kn, f_snow_kn (pintapituudella painotetut keskiarvot; F_b jaettuna kustannuspinnan COMPONENTS-rasterin mukaan, tyhjä ilman sitä), f_total_kn = energia / pintapituus, energy_kj, time_s, speed_m_s, nearest_limit ja limit_margin (1 − arvo / raja, osuuden pienin, 0 = rajalla) rajoista lateral (sivukaltevuus liikkeen poikki), power (yhtälö 2.11) ja, kun COMPONENTS-rasterissa on kustannuspinnan rajakaistat, bearing (1 − pyöräkuorma / sallittu pyöräkuorma), snow (1 − syvyys / syvyysraja) ja obstacle (1 − esteen korkeus / maavara), dominant, floor_share (pituuden osuus, jolla alaraja F_min määrää: siellä f_total ylittää voimien summan, muualla se on yhtä suuri), f_terrain_kn (F_b) ja kunkin rajan marginaali: lateral_margin, power_margin, bearing_margin, snow_margin, obstacle_margin (tyhjä, missä tuntematon, esim. COMPONENTS-rasterissa vain kolme voimakaistaa). Osuuksien energiat ja ajat summautuvat reitin arvoiksi.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../algorithms/route_explain.py" line="116"/>
        <source>&lt;p&gt;&lt;b&gt;Corridor&lt;/b&gt; (OUTPUT_CORRIDOR, optional): for each cell the cost of the best start→end route through it divided by the optimum (one search from the ends and one from each start), where it is at most 1 + CORRIDOR_PCT/100; nodata elsewhere.&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Käytävä&lt;/b&gt; (OUTPUT_CORRIDOR, valinnainen): kullekin solulle sen kautta kulkevan parhaan lähtö→loppu-reitin kustannus jaettuna optimilla (yksi haku loppupisteistä ja yksi kustakin lähtöpisteestä), missä se on enintään 1 + CORRIDOR_PCT/100; muualla nodata.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../algorithms/route_explain.py" line="138"/>
        <source>{0}: the raster has no band named {1}; give the cost surface's OUTPUT_COMPONENTS (bands {2}).</source>
        <translation>{0}: rasterissa ei ole kanavaa nimeltä {1}; anna kustannuspinnan OUTPUT_COMPONENTS (kanavat {2}).</translation>
    </message>
    <message>
        <location filename="../algorithms/route_explain.py" line="158"/>
        <source>{0}: in {1} of {2} passable cells the components do not add up to RESISTANCE; are they from the same cost surface run? The segments split F_b in proportion to them.</source>
        <translation>{0}: {1}/{2} kuljettavassa solussa komponenttien summa ei ole RESISTANCE; ovatko ne samasta kustannuspinnan ajosta? Osuudet jakavat F_b:n niiden suhteessa.</translation>
    </message>
    <message>
        <location filename="../algorithms/route_explain.py" line="189"/>
        <source>{0} route segments written.</source>
        <translation>{0} reittiosuutta kirjoitettu.</translation>
    </message>
    <message>
        <location filename="../algorithms/route_explain.py" line="209"/>
        <source>{0}: give the percentage for OUTPUT_CORRIDOR (0 … 1000).</source>
        <translation>{0}: anna prosentti OUTPUT_CORRIDOR-tulokselle (0 … 1000).</translation>
    </message>
    <message>
        <location filename="../algorithms/scheduler_params.py" line="19"/>
        <source>Dask scheduler (empty: in-process on every core; local:N; tcp://HOST:PORT)</source>
        <translation>Dask-ajoitin (tyhjä: tässä prosessissa kaikilla ytimillä; local:N; tcp://PALVELIN:PORTTI)</translation>
    </message>
    <message>
        <location filename="../algorithms/scheduler_params.py" line="29"/>
        <source>DASK_SCHEDULER: '{0}' is not a Dask scheduler; use empty (in-process), local:N (N worker processes, 1 … 1024) or tcp://HOST:PORT.</source>
        <translation>DASK_SCHEDULER: '{0}' ei ole Dask-ajoitin; käytä tyhjää (tässä prosessissa), local:N (N työprosessia, 1 … 1024) tai tcp://PALVELIN:PORTTI.</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="60"/>
        <source>Inflation pressure p_i [kPa]</source>
        <translation>Täyttöpaine p_i [kPa]</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="61"/>
        <source>Load mass M_L [kg]</source>
        <translation>Kuorman massa M_L [kg]</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="64"/>
        <source>Soil moisture w [%]</source>
        <translation>Maan vesipitoisuus w [%]</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="65"/>
        <source>Snow depth h [m]</source>
        <translation>Lumensyvyys h [m]</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="66"/>
        <source>Frost depth d [m]</source>
        <translation>Roudan syvyys d [m]</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="67"/>
        <source>Young's modulus E [kPa]</source>
        <translation>Kimmomoduuli E [kPa]</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="68"/>
        <source>Cohesion c [kPa]</source>
        <translation>Koheesio c [kPa]</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="69"/>
        <source>Friction angle φ [°]</source>
        <translation>Kitkakulma φ [°]</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="70"/>
        <source>Slope α [°] (uphill +)</source>
        <translation>Kaltevuus α [°] (ylämäki +)</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="76"/>
        <source>Wheel load W [kN]</source>
        <translation>Pyöräkuorma W [kN]</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="77"/>
        <source>Contact pressure q [kPa]</source>
        <translation>Kosketuspaine q [kPa]</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="78"/>
        <source>Sinkage z [m]</source>
        <translation>Uppouma z [m]</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="79"/>
        <source>Rolling coefficient μ_R</source>
        <translation>Vierintävastuskerroin μ_R</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="80"/>
        <source>Safe load / wheel load</source>
        <translation>Turvallinen kuorma / pyöräkuorma</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="81"/>
        <source>F_b [kN]</source>
        <translation>Kulkuvastus F_b [kN]</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="82"/>
        <source>Speed v [m/s]</source>
        <translation>Nopeus v [m/s]</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="83"/>
        <source>Cost [kJ/100 m]</source>
        <translation>Kustannus [kJ/100 m]</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="103"/>
        <source>sensitivity,elasticity,parameters,table,inflation pressure,load,tyre,moisture,snow,frost,slope</source>
        <translation>herkkyys,jousto,parametrit,taulukko,täyttöpaine,rengaspaine,kuorma,rengas,kosteus,lumi,routa,kaltevuus,sensitivity,elasticity,parameters,table,inflation pressure,load,tyre,moisture,snow,frost,slope</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="106"/>
        <location filename="../algorithms/sensitivity.py" line="267"/>
        <location filename="../algorithms/sensitivity.py" line="268"/>
        <source>Sensitivity table</source>
        <translation>Herkkyystaulukko</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="109"/>
        <source>&lt;p&gt;The table form of §7.2: for one machine and one base terrain condition (soil class from the soil table, moisture, snow, frost, slope), each chosen parameter is varied alone over ±RANGE_PCT % in STEPS steps each side (or over the values given in VALUES, e.g. &lt;code&gt;INFLATION_PRESSURE_KPA=200,300,400; SLOPE_DEG=-10,0,10&lt;/code&gt;), and the model's responses are tabulated: wheel load, contact pressure, sinkage, rolling coefficient (of the heavier bogie), safe wheel load margin (safe load / wheel load, smaller bogie value; below 1 the soil fails), F_b, speed and energy cost per 100 m on the slope (F = F_G + F_b floored at 0.015·W, v = min(v_max, P_net/F)).&lt;/p&gt;&lt;p&gt;&lt;b&gt;Elasticity&lt;/b&gt; = (Δoutput/output)/(Δinput/input) against the base (at the base row: central difference). The CSV column &lt;code&gt;elasticity&lt;/code&gt; is the cost's; elasticity_&amp;lt;output&amp;gt; columns give the others. The HTML highlights them and charts each parameter.&lt;/p&gt;&lt;p&gt;A parameter with base 0 has no ± % range: snow and frost depth then run from 0 to ½ the tyre diameter and to 0.5 m, slope from −20° to +20°; others (cohesion of a frictional soil, friction angle of a cohesive soil, load of an unloaded machine) are not used by the model there.&lt;/p&gt;</source>
        <translation>&lt;p&gt;§7.2:n taulukkomuoto: yhdelle koneelle ja yhdelle maaston perustilanteelle (maalajiluokka maalajitaulukosta, kosteus, lumi, routa, kaltevuus) kutakin valittua parametria vaihdellaan yksinään välillä ±RANGE_PCT % STEPS askeleella kumpaankin suuntaan (tai VALUES-parametrissa annetuilla arvoilla, esim. &lt;code&gt;INFLATION_PRESSURE_KPA=200,300,400; SLOPE_DEG=-10,0,10&lt;/code&gt;), ja mallin vasteet taulukoidaan: pyöräkuorma, kosketuspaine, uppouma, vierintävastuskerroin (raskaamman telin), turvallisen pyöräkuorman marginaali (turvallinen kuorma / pyöräkuorma, telien pienempi arvo; alle 1 maa pettää), F_b, nopeus ja energiakustannus 100 metriä kohti rinteessä (F = F_G + F_b, vähintään 0,015·W, v = min(v_max, P_net/F)).&lt;/p&gt;&lt;p&gt;&lt;b&gt;Jousto&lt;/b&gt; = (Δtulos/tulos)/(Δsyöte/syöte) perustilanteeseen verrattuna (perusrivillä keskeisdifferenssi). CSV-sarake &lt;code&gt;elasticity&lt;/code&gt; on kustannuksen jousto; sarakkeet elasticity_&amp;lt;output&amp;gt; antavat muiden tulosten joustot. HTML korostaa ne ja piirtää kaavion kustakin parametrista.&lt;/p&gt;&lt;p&gt;Parametrilla, jonka perusarvo on 0, ei ole ± %-väliä: lumen ja roudan syvyys vaihtelevat silloin välillä 0 … ½ renkaan halkaisijaa ja 0 … 0,5 m, kaltevuus välillä −20° … +20°; muita (kitkamaan koheesio, koheesiomaan kitkakulma, kuormaamattoman koneen kuorma) malli ei tällöin käytä.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="129"/>
        <location filename="../algorithms/soil_params.py" line="63"/>
        <source>Soil table (CSV, soils.csv format; default: shipped)</source>
        <translation>Maalajitaulukko (CSV, soils.csv-muoto; oletus: mukana tuleva)</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="130"/>
        <source>Soil code (from the soil table)</source>
        <translation>Maalajikoodi (maalajitaulukosta)</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="133"/>
        <source>Soil moisture [%] (empty: the soil's natural moisture)</source>
        <translation>Maan vesipitoisuus [%] (tyhjä: maalajin luonnollinen vesipitoisuus)</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="139"/>
        <source>Snow density (eq 3.5 low, 3.6 high)</source>
        <translation>Lumen tiheys (kaava 3.5 pieni, 3.6 suuri)</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="148"/>
        <source>Slope along the move [°] (uphill +)</source>
        <translation>Kaltevuus ajosuunnassa [°] (ylämäki +)</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="151"/>
        <source>Parameters to vary</source>
        <translation>Vaihdeltavat parametrit</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="155"/>
        <source>Range ± [%]</source>
        <translation>Vaihteluväli ± [%]</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="158"/>
        <source>Steps each side</source>
        <translation>Askelia kumpaankin suuntaan</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="162"/>
        <source>Own values (NAME=v1,v2,…; NAME2=…), instead of the range for those parameters</source>
        <translation>Omat arvot (NIMI=a1,a2,…; NIMI2=…) vaihteluvälin sijaan näille parametreille</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="164"/>
        <source>Sensitivity table (CSV)</source>
        <translation>Herkkyystaulukko (CSV)</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="166"/>
        <source>Sensitivity report (HTML)</source>
        <translation>Herkkyysraportti (HTML)</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="229"/>
        <source>Base: F_b = {0:.2f} kN, cost {1:.0f} kJ/100 m, {2}.</source>
        <translation>Perustilanne: F_b = {0:.2f} kN, kustannus {1:.0f} kJ/100 m, {2}.</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="244"/>
        <source>{0} rows for {1} parameter(s).</source>
        <translation>{0} riviä {1} parametrille.</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="270"/>
        <source>Base: soil {0} {1} ({2}), moisture {3:g} %, snow {4:g} m ({5} density{6}), frost {7:g} m, slope {8:g}°. F_b = {9:.2f} kN, speed {10:.2f} m/s, cost {11:.0f} kJ per 100 m — {12}.</source>
        <translation>Perustilanne: maalaji {0} {1} ({2}), vesipitoisuus {3:g} %, lumi {4:g} m ({5} tiheys{6}), routa {7:g} m, kaltevuus {8:g}°. F_b = {9:.2f} kN, nopeus {10:.2f} m/s, kustannus {11:.0f} kJ 100 metriä kohti — {12}.</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="274"/>
        <source>high</source>
        <translation>suuri</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="274"/>
        <source>low</source>
        <translation>pieni</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="274"/>
        <source>, chains</source>
        <translation>, ketjut</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="278"/>
        <source>Values outside the machine's valid range were left out:</source>
        <translation>Koneen sallitun alueen ulkopuoliset arvot jätettiin pois:</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="280"/>
        <source>Elasticities at the base</source>
        <translation>Joustot perustilanteessa</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="280"/>
        <source>(Δoutput/output)/(Δinput/input): 1 means a 10 % change of the parameter changes the output by 10 %. Red |e| ≥ 1, orange ≥ 0.3, yellow ≥ 0.05, grey: (almost) no effect, blank: not defined (base 0).</source>
        <translation>(Δtulos/tulos)/(Δsyöte/syöte): 1 tarkoittaa, että parametrin 10 %:n muutos muuttaa tulosta 10 %. Punainen |e| ≥ 1, oranssi ≥ 0,3, keltainen ≥ 0,05, harmaa: (lähes) ei vaikutusta, tyhjä: ei määritelty (perusarvo 0).</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="283"/>
        <source>Parameter</source>
        <translation>Parametri</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="299"/>
        <source>Base value {0:g}: not used by the model for this soil / machine (no range).</source>
        <translation>Perusarvo {0:g}: malli ei käytä tätä parametria tälle maalajille / koneelle (ei vaihteluväliä).</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="311"/>
        <source>% of the base value</source>
        <translation>% perusarvosta</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="312"/>
        <source>% of the first row</source>
        <translation>% ensimmäisestä rivistä</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="315"/>
        <source>Change %</source>
        <translation>Muutos %</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="316"/>
        <source>Go</source>
        <translation>Ajettava</translation>
    </message>
    <message>
        <location filename="../algorithms/sensitivity.py" line="316"/>
        <source>Elasticity of cost</source>
        <translation>Kustannuksen jousto</translation>
    </message>
    <message>
        <location filename="../algorithms/soil_params.py" line="54"/>
        <source>Soil code raster</source>
        <translation>Maalajikoodien rasteri</translation>
    </message>
    <message>
        <location filename="../algorithms/soil_params.py" line="57"/>
        <source>Soil polygons (instead of the raster)</source>
        <translation>Maalajipolygonit (rasterin sijaan)</translation>
    </message>
    <message>
        <location filename="../algorithms/soil_params.py" line="60"/>
        <source>Soil code field</source>
        <translation>Maalajikoodin kenttä</translation>
    </message>
    <message>
        <location filename="../algorithms/soil_params.py" line="66"/>
        <source>Soil codes are (terrain_mobility: the soil table's; metsakeskus: Forest Centre soiltype)</source>
        <translation>Maalajikoodit ovat (terrain_mobility: maalajitaulukon; metsakeskus: Metsäkeskuksen soiltype)</translation>
    </message>
    <message>
        <location filename="../algorithms/soil_params.py" line="93"/>
        <source>Give exactly one soil input: SOIL (raster) or SOIL_VECTOR (polygons).</source>
        <translation>Anna täsmälleen yksi maalajisyöte: SOIL (rasteri) tai SOIL_VECTOR (polygonit).</translation>
    </message>
    <message>
        <location filename="../algorithms/soil_params.py" line="95"/>
        <source>SOIL_FIELD: choose the numeric soil code field of SOIL_VECTOR.</source>
        <translation>SOIL_FIELD: valitse SOIL_VECTOR-tason numeerinen maalajikoodin kenttä.</translation>
    </message>
    <message>
        <location filename="../algorithms/soil_params.py" line="112"/>
        <source>{0}: {1} is not a whole soil code (soil codes are integers; was the soil raster resampled bilinearly or averaged?).</source>
        <translation>{0}: {1} ei ole kokonainen maalajikoodi (maalajikoodit ovat kokonaislukuja; onko maalajirasteri uudelleennäytteistetty bilineaarisesti tai keskiarvoistettu?).</translation>
    </message>
    <message>
        <location filename="../algorithms/soil_params.py" line="115"/>
        <source>{0}: soil code(s) not in the soil table {1}: {2}. Add them to a copy of soils.csv and give it as SOIL_TABLE.</source>
        <translation>{0}: maalajikoodeja puuttuu maalajitaulukosta {1}: {2}. Lisää ne soils.csv-tiedoston kopioon ja anna se SOIL_TABLE-syötteenä.</translation>
    </message>
    <message>
        <location filename="../algorithms/soil_params.py" line="126"/>
        <source>SOIL_TABLE: {0}</source>
        <translation>SOIL_TABLE: {0}</translation>
    </message>
    <message>
        <location filename="../algorithms/soil_params.py" line="131"/>
        <source>SOIL_TABLE: the Metsäkeskus soil types map to soil code(s) {0} that the soil table {1} does not have.</source>
        <translation>SOIL_TABLE: Metsäkeskuksen maaperäkoodit vastaavat maalajikoodeja {0}, joita maalajitaulukossa {1} ei ole.</translation>
    </message>
    <message>
        <location filename="../algorithms/soil_params.py" line="148"/>
        <source>SOIL: {0}</source>
        <translation>SOIL: {0}</translation>
    </message>
    <message>
        <location filename="../algorithms/soil_params.py" line="157"/>
        <source>SOIL_VECTOR: the vector layer could not be read.</source>
        <translation>SOIL_VECTOR: vektoritasoa ei voitu lukea.</translation>
    </message>
    <message>
        <location filename="../algorithms/soil_params.py" line="160"/>
        <source>SOIL_VECTOR: the vector layer has no valid CRS.</source>
        <translation>SOIL_VECTOR: vektoritasolla ei ole kelvollista koordinaattijärjestelmää.</translation>
    </message>
    <message>
        <location filename="../algorithms/soil_params.py" line="162"/>
        <source>SOIL_VECTOR is in a geographic CRS ({0}, degrees): reproject it to a projected CRS (metres) or give a grid raster.</source>
        <translation>SOIL_VECTOR on maantieteellisessä koordinaattijärjestelmässä ({0}, asteina): projisoi se tasokoordinaatistoon (metrit) tai anna hilarasteri.</translation>
    </message>
    <message>
        <location filename="../algorithms/soil_params.py" line="165"/>
        <source>CELL_SIZE must be &gt; 0 m, got {0}.</source>
        <translation>CELL_SIZE:n on oltava &gt; 0 m, annettu {0}.</translation>
    </message>
    <message>
        <location filename="../algorithms/soil_params.py" line="168"/>
        <source>SOIL_VECTOR: the vector layer has no features.</source>
        <translation>SOIL_VECTOR: vektoritasolla ei ole kohteita.</translation>
    </message>
    <message>
        <location filename="../algorithms/soil_params.py" line="203"/>
        <source>SOIL_FIELD: SOIL_VECTOR has no field '{0}'.</source>
        <translation>SOIL_FIELD: SOIL_VECTOR-tasolla ei ole kenttää '{0}'.</translation>
    </message>
    <message>
        <location filename="../algorithms/soil_params.py" line="225"/>
        <location filename="../algorithms/soil_params.py" line="231"/>
        <source>SOIL_FIELD: non-numeric soil codes: {0}</source>
        <translation>SOIL_FIELD: ei-numeerisia maalajikoodeja: {0}</translation>
    </message>
    <message>
        <location filename="../algorithms/soil_params.py" line="226"/>
        <location filename="../algorithms/soil_params.py" line="232"/>
        <source>SOIL_VECTOR: no polygon with a soil code.</source>
        <translation>SOIL_VECTOR: yhdelläkään polygonilla ei ole maalajikoodia.</translation>
    </message>
    <message>
        <location filename="../algorithms/soil_params.py" line="238"/>
        <source>{0}: soil code(s) {1} are not Metsäkeskus soil types (SOIL_CODE_LIST = metsakeskus; the codes are listed in resources/metsakeskus_soiltypes.csv). Check SOIL_FIELD (soiltype) or choose SOIL_CODE_LIST = terrain_mobility.</source>
        <translation>{0}: maalajikoodit {1} eivät ole Metsäkeskuksen maaperäkoodeja (SOIL_CODE_LIST = metsakeskus; koodit ovat tiedostossa resources/metsakeskus_soiltypes.csv). Tarkista SOIL_FIELD (soiltype) tai valitse SOIL_CODE_LIST = terrain_mobility.</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="129"/>
        <source>{0} = {1:g} m is larger than the DEM ({2:g} m): every window is the whole grid.</source>
        <translation>{0} = {1:g} m on suurempi kuin korkeusmalli ({2:g} m): jokainen ikkuna on koko ruudukko.</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="132"/>
        <source>{0} = {1:g} m is less than 3 cells ({2:g} m): most stands will be flagged.</source>
        <translation>{0} = {1:g} m on alle 3 solua ({2:g} m): useimmat kuviot merkitään.</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="156"/>
        <source>Routing {0} stands in {1} tiles of {2:g} m with a halo of {3:g} m ({4})…</source>
        <translation>Reititetään {0} kuviota {1} ruudussa ({2:g} m), reunavyöhyke {3:g} m ({4})…</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="157"/>
        <source>in this process</source>
        <translation>tässä prosessissa</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="173"/>
        <source>the best route may leave the halo of MAX_FORWARDING_M = {0:g} m around its tile (this is the best route inside it); increase MAX_FORWARDING_M</source>
        <translation>paras reitti voi kulkea ruudun ympärillä olevan MAX_FORWARDING_M = {0:g} m reunavyöhykkeen ulkopuolella (tämä on paras reitti sen sisällä); suurenna MAX_FORWARDING_M</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="176"/>
        <source>no route within the halo of MAX_FORWARDING_M = {0:g} m around its tile; increase MAX_FORWARDING_M</source>
        <translation>ei reittiä ruudun ympärillä olevan MAX_FORWARDING_M = {0:g} m reunavyöhykkeen sisällä; suurenna MAX_FORWARDING_M</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="192"/>
        <source>stands,forwarding,forwarding distance,landing,roadside,road,forest,haulage,route,least cost</source>
        <translation>kuvio,metsikkökuvio,lähikuljetus,kuljetusmatka,varastopaikka,tienvarsi,tie,metsä,reitti,stands,forwarding,forwarding distance,landing,roadside,road,forest,haulage,route,least cost</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="199"/>
        <source>Stands to road (forwarding routes and landings)</source>
        <translation>Kuviolta tielle (kuljetusreitit ja varastopaikat)</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="221"/>
        <source>Roads on the grid</source>
        <translation>Tiet hilaan</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="226"/>
        <source>{0} road cells on the DEM grid, {1} of them passable (landing candidates).</source>
        <translation>Korkeusmallin hilalla {0} tiesolua, joista {1} ajettavia (varastopaikkaehdokkaita).</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="228"/>
        <source>Stands and their haulage centres</source>
        <translation>Kuviot ja niiden kuljetuskeskipisteet</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="232"/>
        <source>Searching the routes to the roads</source>
        <translation>Reittien haku teille</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="234"/>
        <source>no road cell within the DEM</source>
        <translation>korkeusmallin alueella ei ole tiesolua</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="235"/>
        <source>every road cell is no-go in the cost surface</source>
        <translation>jokainen tiesolu on kustannuspinnassa ajokelvoton</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="244"/>
        <source>Accumulating the cost to the roads from {0} road cells ({1} neighbours, {2})…</source>
        <translation>Kerrytetään kustannusta teille {0} tiesolusta ({1} naapuria, {2})…</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="250"/>
        <source>Landings and forwarding figures</source>
        <translation>Varastopaikat ja metsäkuljetuksen tunnusluvut</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="258"/>
        <source>Searching the empty legs from the landings to the stands</source>
        <translation>Haetaan tyhjänä ajon reitit varastopaikoilta kuvioille</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="260"/>
        <source>Writing the stands, routes and landings</source>
        <translation>Kuvioiden, reittien ja varastopaikkojen kirjoitus</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="277"/>
        <source>{0} tiles of {1:g} m with a halo of {2:g} m; {3} of {4} stands proved equal to one search over the whole grid.</source>
        <translation>{0} ruutua ({1:g} m), reunavyöhyke {2:g} m; {3}/{4} kuviolle osoitettu sama tulos kuin yhdellä koko ruudukon haulla.</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="281"/>
        <source>{0} stand(s) flagged halo_exceeded = 1: their best route may leave the halo of MAX_FORWARDING_M = {1:g} m around their tile (their route is the best inside it); increase MAX_FORWARDING_M.</source>
        <translation>{0} kuviota merkitty halo_exceeded = 1: niiden paras reitti voi kulkea ruudun ympärillä olevan MAX_FORWARDING_M = {1:g} m reunavyöhykkeen ulkopuolella (niiden reitti on paras sen sisällä); suurenna MAX_FORWARDING_M.</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="287"/>
        <source>{0} of {1} stands reach a road; mean forwarding distance {2:.0f} m; {3} landings.</source>
        <translation>{0}/{1} kuviota pääsee tielle; keskimääräinen kuljetusmatka {2:.0f} m; {3} varastopaikkaa.</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad.py" line="291"/>
        <source>Stand {0}: not reachable — {1}</source>
        <translation>Kuvio {0}: ei saavutettavissa — {1}</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_cycle.py" line="41"/>
        <source>{0}: cells are negative; a horizontal resistance F_b is ≥ 0 kN (use the cost surface's OUTPUT_RESISTANCE).</source>
        <translation>{0}: soluissa on negatiivisia arvoja; vaakasuora kulkuvastus F_b on ≥ 0 kN (käytä kustannuspinnan OUTPUT_RESISTANCE-tulosta).</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_cycle.py" line="55"/>
        <source>reachable empty but not loaded: {0}</source>
        <translation>saavutettavissa tyhjänä mutta ei kuormattuna: {0}</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_cycle.py" line="57"/>
        <source>no empty route from the landing to the stand (RESISTANCE_EMPTY)</source>
        <translation>ei tyhjänä ajon reittiä varastopaikalta kuviolle (RESISTANCE_EMPTY)</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_inputs.py" line="48"/>
        <source>haulage centre outside the DEM</source>
        <translation>kuljetuskeskipiste korkeusmallin ulkopuolella</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_inputs.py" line="55"/>
        <source>haulage centre {0}</source>
        <translation>kuljetuskeskipiste: {0}</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_inputs.py" line="68"/>
        <source>no passable route to any road: the stand is cut off by no-go terrain</source>
        <translation>ei ajettavaa reittiä millekään tielle: ajokelvoton maasto eristää kuvion</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_inputs.py" line="84"/>
        <source>ROADS: the vector layer could not be read.</source>
        <translation>ROADS: vektoritasoa ei voitu lukea.</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_inputs.py" line="86"/>
        <source>ROADS: the vector layer has no valid CRS.</source>
        <translation>ROADS: vektoritasolla ei ole kelvollista koordinaattijärjestelmää.</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_inputs.py" line="104"/>
        <source>ROADS: feature {0} cannot be reprojected to the DEM CRS: {1}</source>
        <translation>ROADS: kohdetta {0} ei voi projisoida korkeusmallin koordinaattijärjestelmään: {1}</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_inputs.py" line="108"/>
        <source>ROADS: the filter {0} selects no road (of {1} features). Loosen the expression.</source>
        <translation>ROADS: suodatin {0} ei valitse yhtään tietä ({1} kohteesta). Väljennä lauseketta.</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_inputs.py" line="110"/>
        <source>ROADS: the layer has no road lines.</source>
        <translation>ROADS: tasolla ei ole tieviivoja.</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_inputs.py" line="119"/>
        <location filename="../algorithms/standstoroad_inputs.py" line="122"/>
        <source>ROADS: no road lies within the DEM (check the layers' extents and CRS).</source>
        <translation>ROADS: yksikään tie ei ole korkeusmallin alueella (tarkista tasojen laajuudet ja koordinaattijärjestelmät).</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_inputs.py" line="129"/>
        <source>STANDS: the vector layer could not be read.</source>
        <translation>STANDS: vektoritasoa ei voitu lukea.</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_inputs.py" line="131"/>
        <source>STANDS: the vector layer has no valid CRS.</source>
        <translation>STANDS: vektoritasolla ei ole kelvollista koordinaattijärjestelmää.</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_inputs.py" line="138"/>
        <source>STAND_ID_FIELD: STANDS has no field '{0}'.</source>
        <translation>STAND_ID_FIELD: STANDS-tasolla ei ole kenttää '{0}'.</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_inputs.py" line="143"/>
        <source>WEIGHT_FIELD: STANDS has no field '{0}'.</source>
        <translation>WEIGHT_FIELD: STANDS-tasolla ei ole kenttää '{0}'.</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_inputs.py" line="160"/>
        <source>the stand has no geometry</source>
        <translation>kuviolla ei ole geometriaa</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_inputs.py" line="165"/>
        <source>cannot reproject the stand to the DEM CRS: {0}</source>
        <translation>kuviota ei voi projisoida korkeusmallin koordinaattijärjestelmään: {0}</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_inputs.py" line="173"/>
        <source>invalid geometry that cannot be repaired</source>
        <translation>virheellinen geometria, jota ei voi korjata</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_inputs.py" line="176"/>
        <source>Stand {0}: invalid geometry repaired (makeValid).</source>
        <translation>Kuvio {0}: virheellinen geometria korjattu (makeValid).</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_inputs.py" line="181"/>
        <source>STANDS: the layer has no features.</source>
        <translation>STANDS: tasolla ei ole kohteita.</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_inputs.py" line="211"/>
        <source>CENTRE volume_weighted without VOLUME_RASTER: the cells are weighted by area.</source>
        <translation>CENTRE volume_weighted ilman VOLUME_RASTER-rasteria: solut painotetaan pinta-alalla.</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_inputs.py" line="219"/>
        <source>Stand {0}: no weighted cell centre inside; using a point on its surface.</source>
        <translation>Kuvio {0}: painotettu keskipiste ei ole kuvion sisällä; käytetään kuvion pinnalla olevaa pistettä.</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_outputs.py" line="188"/>
        <source>forwarding distance {0}–{1} m</source>
        <translation>kuljetusmatka {0}–{1} m</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_outputs.py" line="188"/>
        <source>forwarding distance ≥ {0} m</source>
        <translation>kuljetusmatka ≥ {0} m</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_outputs.py" line="196"/>
        <source>no route to a road</source>
        <translation>ei reittiä tielle</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_params.py" line="83"/>
        <source>&lt;p&gt;For every tree stand (§4) the cheapest off-road route of the machine from the stand's haulage centre to the nearest reachable road cell (§5), on the cost surface of §7: moves priced by the route model of &lt;i&gt;Optimal route&lt;/i&gt; (slope resistance of table 3.1 in the direction of travel, F_b of the cells, lateral-inclination and power go/no-go per move).&lt;/p&gt;&lt;p&gt;One multi-source search runs from all road cells on the reversed graph, so each stand's cost is exact for travel &lt;b&gt;from the stand to the road&lt;/b&gt;, and the run time hardly grows with the number of stands.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Inputs&lt;/b&gt;: stand polygons (optional id field and volume/weight field), road lines with an optional filter expression for the roads that can take a landing (e.g. &lt;code&gt;"road_class" &amp;gt;= 5&lt;/code&gt;), the DEM (projected CRS), the RESISTANCE raster of &lt;i&gt;Cost surface&lt;/i&gt; (F_b, kN; nodata = no-go) and optionally its coefficient of disadvantage raster and its reason raster (to say why a stand's centre is no-go). The graphical-modeller model &lt;i&gt;Stands to road with season&lt;/i&gt; chains wetness and frost depth → cost surface → this algorithm.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Haulage centre&lt;/b&gt;: the polygon centroid (may fall outside a concave stand), a point guaranteed on the polygon, or the mean of the stand's cells weighted by the VOLUME_RASTER (m³/ha) — by cell area, i.e. the mean of the cell centres, when no volume raster is given.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Outputs&lt;/b&gt;: routes (one line per reachable stand, with the attributes of &lt;i&gt;Optimal route&lt;/i&gt;), the stands with forwarding distance (horizontal route length, m), surface distance, cost, energy, time, reachable yes/no and the reason, and the landings (one point per road cell that receives stands, with the number of stands, their ids, their summed weight and the road's attributes). Invalid geometries are repaired; multipart stands are one stand.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Forwarding cycle&lt;/b&gt;: with RESISTANCE_EMPTY (the Cost surface of the same machine without load, load mass 0) the empty leg is routed too, from the stand's landing to the stand, with the unloaded weight and the empty driving speeds; the loaded leg runs stand → road on RESISTANCE with the loaded weight. OUTPUT_STANDS then has empty_time_s, loaded_time_s, cycle_time_s = empty + loaded [s], empty_energy_kj and loaded_energy_kj [kJ]; OUTPUT_ROUTES has one line per leg, its &lt;code&gt;leg&lt;/code&gt; field says empty or loaded. A stand that is reachable empty but not loaded is reported so (reachable = no, its empty leg from the nearest road cell).&lt;/p&gt;</source>
        <translation>&lt;p&gt;Jokaiselle metsikkökuviolle (§4) koneen edullisin maastoreitti kuvion kuljetuskeskipisteestä lähimpään saavutettavaan tiesoluun (§5) §7:n kustannuspinnalla: siirtymät hinnoitellaan &lt;i&gt;Optimaalisen reitin&lt;/i&gt; reittimallilla (taulukon 3.1 kaltevuusvastus ajosuunnassa, solujen F_b, sivukaltevuuden ja tehon ajettavuusehdot siirtymittäin).&lt;/p&gt;&lt;p&gt;Yksi monilähdehaku lähtee kaikista tiesoluista käännetyssä verkossa, joten kunkin kuvion kustannus on tarkka ajolle &lt;b&gt;kuviolta tielle&lt;/b&gt;, eikä ajoaika juuri kasva kuvioiden määrän mukana.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Syötteet&lt;/b&gt;: kuviopolygonit (valinnainen tunnuskenttä ja tilavuus-/painokenttä), tieviivat ja valinnainen suodatinlauseke teille, joille voi tehdä varastopaikan (esim. &lt;code&gt;"road_class" &amp;gt;= 5&lt;/code&gt;), korkeusmalli (tasokoordinaatisto), &lt;i&gt;Kustannuspinnan&lt;/i&gt; RESISTANCE-rasteri (F_b, kN; nodata = ajokelvoton) ja valinnaisesti sen haittakerroinrasteri ja syyrasteri (kertomaan, miksi kuvion keskipiste on ajokelvoton). Graafisen mallintajan malli &lt;i&gt;Stands to road with season&lt;/i&gt; ketjuttaa märkyys ja roudan syvyys → kustannuspinta → tämä algoritmi.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Kuljetuskeskipiste&lt;/b&gt;: polygonin painopiste (voi osua koveran kuvion ulkopuolelle), polygonin sisällä varmasti oleva piste tai kuvion solujen keskiarvo VOLUME_RASTER-rasterin (m³/ha) tilavuuksilla painotettuna — ilman tilavuusrasteria solujen pinta-alalla eli solujen keskipisteiden keskiarvo.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Tulokset&lt;/b&gt;: reitit (yksi viiva saavutettavaa kuviota kohti &lt;i&gt;Optimaalisen reitin&lt;/i&gt; ominaisuustiedoin), kuviot kuljetusmatkoineen (reitin vaakapituus, m), pintamatka, kustannus, energia, aika, saavutettavuus kyllä/ei ja syy, sekä varastopaikat (yksi piste jokaista kuvioita vastaanottavaa tiesolua kohti: kuvioiden määrä, niiden tunnukset, yhteenlaskettu paino ja tien ominaisuustiedot). Virheelliset geometriat korjataan; moniosainen kuvio on yksi kuvio.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Kuljetussykli&lt;/b&gt;: kun RESISTANCE_EMPTY (saman koneen Kustannuspinta ilman kuormaa, kuorman massa 0) annetaan, myös tyhjänä ajo reititetään kuvion varastopaikalta kuviolle kuormaamattoman koneen painolla ja tyhjänä ajon nopeuksilla; kuormattuna ajo kulkee kuviolta tielle RESISTANCE-rasterilla kuormatun koneen painolla. OUTPUT_STANDS saa silloin kentät empty_time_s, loaded_time_s, cycle_time_s = tyhjänä + kuormattuna [s], empty_energy_kj ja loaded_energy_kj [kJ]; OUTPUT_ROUTES sisältää yhden viivan kutakin ajoa kohti, ja sen &lt;code&gt;leg&lt;/code&gt;-kenttä kertoo empty tai loaded. Kuvio, jolle pääsee tyhjänä mutta ei kuormattuna, raportoidaan niin (reachable = no, tyhjänä ajo lähimmästä tiesolusta).&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_params.py" line="114"/>
        <source>&lt;p&gt;&lt;b&gt;Region scale: tiles and a Dask cluster&lt;/b&gt; (advanced): with TILE_SIZE_M &amp;gt; 0 or a DASK_SCHEDULER the stands are routed in tiles of TILE_SIZE_M [m] (0: automatic, 4 × MAX_FORWARDING_M), grouped by the tile of their haulage centre's cell; each tile is routed in a window of the tile and a halo of MAX_FORWARDING_M [m] (default 2000 m) around it, from the road cells in the window, and the tiles run in this process or on the Dask cluster of DASK_SCHEDULER (empty: in process; local:N: N local worker processes; tcp://HOST:PORT: an existing scheduler; see docs/cluster.md). A stand's result is the single-machine run's whenever the window proves that no route leaving it can be cheaper (reaching the window's border costs at least the stand's route to the road). A stand for which that cannot be proved keeps the best route inside its window but is &lt;b&gt;flagged&lt;/b&gt;: OUTPUT_STANDS has the field &lt;code&gt;halo_exceeded&lt;/code&gt; (1 = the best route may leave the halo: increase MAX_FORWARDING_M; 0 = exact), and the log counts them. Without TILE_SIZE_M and DASK_SCHEDULER one search covers the whole grid, as before, and there is no such field.&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Aluetaso: ruudut ja Dask-klusteri&lt;/b&gt; (lisäasetus): kun TILE_SIZE_M &amp;gt; 0 tai DASK_SCHEDULER on annettu, kuviot reititetään TILE_SIZE_M [m] kokoisissa ruuduissa (0: automaattinen, 4 × MAX_FORWARDING_M) sen ruudun mukaan, jossa kuvion kuljetuskeskipisteen solu on; kukin ruutu reititetään ikkunassa, joka on ruutu ja sen ympärillä MAX_FORWARDING_M [m] (oletus 2000 m) reunavyöhyke, ikkunan tiesoluista, ja ruudut ajetaan tässä prosessissa tai DASK_SCHEDULER-klusterissa (tyhjä: tässä prosessissa; local:N: N paikallista työprosessia; tcp://HOST:PORT: olemassa oleva ajastin; ks. docs/cluster.md). Kuvion tulos on sama kuin yhden koneen ajossa aina, kun ikkuna osoittaa, ettei sieltä poistuva reitti voi olla halvempi (ikkunan reunalle pääsy maksaa vähintään kuvion reitin tielle). Kuvio, jolle tätä ei voida osoittaa, saa parhaan reitin ikkunansa sisältä mutta &lt;b&gt;merkitään&lt;/b&gt;: OUTPUT_STANDS-tasolla on kenttä &lt;code&gt;halo_exceeded&lt;/code&gt; (1 = paras reitti voi kulkea reunavyöhykkeen ulkopuolella: suurenna MAX_FORWARDING_M; 0 = tarkka), ja loki laskee ne. Ilman TILE_SIZE_M- ja DASK_SCHEDULER-parametreja yksi haku kattaa koko ruudukon kuten ennenkin, eikä kenttää ole.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_params.py" line="127"/>
        <source>&lt;p&gt;In Stands to road a segment's route_id is the position of its route in OUTPUT_ROUTES (1, 2, …).&lt;/p&gt;</source>
        <translation>&lt;p&gt;Kuviolta tielle -algoritmissa osuuden route_id on sen reitin järjestysnumero OUTPUT_ROUTES-tasossa (1, 2, …).&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_params.py" line="128"/>
        <source>&lt;p&gt;With RESISTANCE_EMPTY the segments are those of the loaded legs.&lt;/p&gt;</source>
        <translation>&lt;p&gt;RESISTANCE_EMPTY-rasterin kanssa osuudet ovat kuormattuna ajon reittien osuuksia.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_params.py" line="138"/>
        <source>Tree stands (polygons)</source>
        <translation>Metsikkökuviot (polygonit)</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_params.py" line="140"/>
        <source>Stand id field (empty: feature id)</source>
        <translation>Kuviotunnuksen kenttä (tyhjä: kohteen id)</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_params.py" line="143"/>
        <source>Volume / weight field (e.g. m³), summed per landing</source>
        <translation>Tilavuus- / painokenttä (esim. m³), summataan varastopaikoittain</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_params.py" line="146"/>
        <source>Roads (lines)</source>
        <translation>Tiet (viivat)</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_params.py" line="148"/>
        <source>Roads that can take a landing (filter expression; empty: all)</source>
        <translation>Tiet, joille voi tehdä varastopaikan (suodatinlauseke; tyhjä: kaikki)</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_params.py" line="152"/>
        <source>Coefficient of disadvantage raster (Cost surface output; nodata = forbidden)</source>
        <translation>Haittakerroinrasteri (Kustannuspinnan tulos; nodata = kielletty)</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_params.py" line="156"/>
        <source>No-go reason raster (Cost surface output, for messages)</source>
        <translation>Ajokelvottomuuden syyrasteri (Kustannuspinnan tulos, ilmoituksia varten)</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_params.py" line="158"/>
        <source>Horizontal resistance F_b of the machine without load [kN] (Cost surface with load 0; optional: also routes the empty leg road → stand)</source>
        <translation>Kuormaamattoman koneen vaakasuora kulkuvastus F_b [kN] (Kustannuspinta kuorman massalla 0; valinnainen: reititetään myös tyhjänä ajo tieltä kuviolle)</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_params.py" line="161"/>
        <source>Growing stock raster [m³/ha] (for the volume-weighted centre)</source>
        <translation>Puustotilavuusrasteri [m³/ha] (tilavuuspainotettua keskipistettä varten)</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_params.py" line="162"/>
        <source>Haulage centre of a stand</source>
        <translation>Kuvion kuljetuskeskipiste</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_params.py" line="168"/>
        <source>Forwarding routes</source>
        <translation>Kuljetusreitit</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_params.py" line="170"/>
        <source>Stands with forwarding distance</source>
        <translation>Kuviot kuljetusmatkoineen</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_params.py" line="172"/>
        <source>Landings</source>
        <translation>Varastopaikat</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_params.py" line="175"/>
        <source>Halo around each tile: the window a tile is routed in [m] (with TILE_SIZE_M or DASK_SCHEDULER)</source>
        <translation>Reunavyöhyke kunkin ruudun ympärillä: ikkuna, jossa ruutu reititetään [m] (TILE_SIZE_M tai DASK_SCHEDULER)</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_params.py" line="179"/>
        <source>Tile size [m] (0: one search over the whole grid; automatic 4 × MAX_FORWARDING_M with DASK_SCHEDULER)</source>
        <translation>Ruudun koko [m] (0: yksi haku koko ruudukossa; DASK_SCHEDULER-parametrin kanssa automaattisesti 4 × MAX_FORWARDING_M)</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_params.py" line="183"/>
        <source>Number of stands</source>
        <translation>Kuvioiden määrä</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_params.py" line="184"/>
        <source>Number of stands with a route</source>
        <translation>Kuvioita, joilla on reitti</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_params.py" line="186"/>
        <source>Mean forwarding distance of the reachable stands [m]</source>
        <translation>Saavutettavien kuvioiden keskimääräinen kuljetusmatka [m]</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_params.py" line="187"/>
        <source>Mean one-way driving time [s]</source>
        <translation>Keskimääräinen yhdensuuntainen ajoaika [s]</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_params.py" line="189"/>
        <source>Weight-weighted mean forwarding distance [m]</source>
        <translation>Painolla painotettu keskimääräinen kuljetusmatka [m]</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_params.py" line="199"/>
        <source>ROAD_FILTER: {0}</source>
        <translation>ROAD_FILTER: {0}</translation>
    </message>
    <message>
        <location filename="../algorithms/standstoroad_params.py" line="205"/>
        <source>{0}: {1:g} m is not a length {2} m; give a finite length {2} m.</source>
        <translation>{0}: {1:g} m ei ole pituus {2} m; anna äärellinen pituus {2} m.</translation>
    </message>
    <message>
        <location filename="../algorithms/styling.py" line="125"/>
        <source>not a stream</source>
        <translation>ei uoma</translation>
    </message>
    <message>
        <location filename="../algorithms/styling.py" line="126"/>
        <source>stream cell</source>
        <translation>uomasolu</translation>
    </message>
    <message>
        <location filename="../algorithms/styling.py" line="145"/>
        <source>several limits: {0}</source>
        <translation>useita rajoja: {0}</translation>
    </message>
    <message>
        <location filename="../algorithms/styling.py" line="163"/>
        <source>no chains needed</source>
        <translation>ketjuja ei tarvita</translation>
    </message>
    <message>
        <location filename="../algorithms/styling.py" line="164"/>
        <source>tyre chains needed</source>
        <translation>rengasketjut tarvitaan</translation>
    </message>
    <message>
        <location filename="../algorithms/styling.py" line="187"/>
        <source>sure go (P(no-go) ≤ {0:g} %)</source>
        <translation>varmasti kuljettava (P(ei kuljettava) ≤ {0:g} %)</translation>
    </message>
    <message>
        <location filename="../algorithms/styling.py" line="189"/>
        <source>uncertain</source>
        <translation>epävarma</translation>
    </message>
    <message>
        <location filename="../algorithms/styling.py" line="191"/>
        <source>sure no-go (P(no-go) ≥ {0:g} %)</source>
        <translation>varmasti kulkukelvoton (P(ei kuljettava) ≥ {0:g} %)</translation>
    </message>
    <message>
        <location filename="../algorithms/trafficabilityrisk.py" line="66"/>
        <source>Probability of no-go P (fraction of the members, 0–1)</source>
        <translation>Kulkukelvottomuuden todennäköisyys P (osuus jäsenistä, 0–1)</translation>
    </message>
    <message>
        <location filename="../algorithms/trafficabilityrisk.py" line="67"/>
        <source>P(no-go)</source>
        <translation>P(ei kuljettava)</translation>
    </message>
    <message>
        <location filename="../algorithms/trafficabilityrisk.py" line="69"/>
        <source>Median horizontal resistance F_b over the passable members [kN]</source>
        <translation>Vaakasuuntaisen vastuksen F_b mediaani kuljettavissa jäsenissä [kN]</translation>
    </message>
    <message>
        <location filename="../algorithms/trafficabilityrisk.py" line="70"/>
        <source>Resistance F_b, median (kN)</source>
        <translation>Vastus F_b, mediaani (kN)</translation>
    </message>
    <message>
        <location filename="../algorithms/trafficabilityrisk.py" line="72"/>
        <source>90 % quantile of F_b over the passable members [kN]</source>
        <translation>F_b:n 90 %:n kvantiili kuljettavissa jäsenissä [kN]</translation>
    </message>
    <message>
        <location filename="../algorithms/trafficabilityrisk.py" line="73"/>
        <source>Resistance F_b, 90 % (kN)</source>
        <translation>Vastus F_b, 90 % (kN)</translation>
    </message>
    <message>
        <location filename="../algorithms/trafficabilityrisk.py" line="75"/>
        <location filename="../algorithms/trafficabilityrisk.py" line="76"/>
        <source>Most frequent no-go reason</source>
        <translation>Yleisin kulkukelvottomuuden syy</translation>
    </message>
    <message>
        <location filename="../algorithms/trafficabilityrisk.py" line="92"/>
        <source>risk,uncertainty,ensemble,probability,no-go,trafficability,stochastic,monte carlo</source>
        <translation>riski,epävarmuus,parviennuste,todennäköisyys,kulkukelvoton,kulkukelpoisuus,stokastinen,monte carlo</translation>
    </message>
    <message>
        <location filename="../algorithms/trafficabilityrisk.py" line="97"/>
        <source>Trafficability risk (probability of no-go)</source>
        <translation>Kulkukelpoisuusriski (kulkukelvottomuuden todennäköisyys)</translation>
    </message>
    <message>
        <location filename="../algorithms/trafficabilityrisk.py" line="100"/>
        <source>&lt;p&gt;How sure is the go? Evaluates the cost surface (same inputs and parameters as &lt;i&gt;Cost surface&lt;/i&gt;) for an ensemble of &lt;b&gt;MEMBERS&lt;/b&gt; members whose soil parameters and conditions differ, and writes per cell the &lt;b&gt;probability of no-go&lt;/b&gt; (fraction of the members, 0–1), the median and 90 % quantile of the horizontal resistance F_b (kN) over the members in which the cell is passable, and the most frequent no-go reason (bit of the legend below).&lt;/p&gt;&lt;p&gt;&lt;b&gt;SOIL_SPREAD&lt;/b&gt;: every numeric field of each soil class is drawn uniformly between its &lt;code&gt;&amp;lt;field&amp;gt;_min&lt;/code&gt; and &lt;code&gt;&amp;lt;field&amp;gt;_max&lt;/code&gt; columns of the soil table (the ranges of the paper's tables 3.2–3.6; a field without them keeps its value), once per member and soil class: neighbouring cells of one soil agree. &lt;b&gt;MOISTURE_SD_PCT&lt;/b&gt; (% water content), &lt;b&gt;FROST_DEPTH_SD_M&lt;/b&gt; and &lt;b&gt;SNOW_DEPTH_SD_M&lt;/b&gt; (m) are standard deviations of normal errors per member and cell, truncated at zero. A condition raster with several bands is an ensemble: member i uses band i mod n (e.g. 51 weather members). &lt;b&gt;SEED&lt;/b&gt;: the same seed gives the same result, whatever the block size.&lt;/p&gt;&lt;p&gt;The P(no-go) map is styled as sure go (P ≤ SURE_GO_P, default 0.1), uncertain and sure no-go (P ≥ SURE_NOGO_P, default 0.9), as FMI calls go/no-go only where 90 % of its forecast members agree. Give it to the route algorithms' P_NOGO input with MAX_P_NOGO to route around the uncertain cells.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Kuinka varma kulkukelpoisuus on? Laskee kustannuspinnan (samat syötteet ja parametrit kuin &lt;i&gt;Kustannuspinnassa&lt;/i&gt;) &lt;b&gt;MEMBERS&lt;/b&gt; jäsenen parvelle, joiden maaparametrit ja olosuhteet eroavat, ja kirjoittaa jokaiselle solulle &lt;b&gt;kulkukelvottomuuden todennäköisyyden&lt;/b&gt; (osuus jäsenistä, 0–1), vaakasuuntaisen vastuksen F_b (kN) mediaanin ja 90 %:n kvantiilin niissä jäsenissä, joissa solu on kuljettava, sekä yleisimmän kulkukelvottomuuden syyn (alla olevan selitteen bitti).&lt;/p&gt;&lt;p&gt;&lt;b&gt;SOIL_SPREAD&lt;/b&gt;: jokaisen maalajin jokainen numeerinen kenttä arvotaan tasajakaumasta maalajitaulukon sarakkeiden &lt;code&gt;&amp;lt;kenttä&amp;gt;_min&lt;/code&gt; ja &lt;code&gt;&amp;lt;kenttä&amp;gt;_max&lt;/code&gt; väliltä (julkaisun taulukoiden 3.2–3.6 vaihteluvälit; kenttä ilman niitä pitää arvonsa), kerran jäsentä ja maalajia kohden: saman maalajin vierekkäiset solut ovat samaa mieltä. &lt;b&gt;MOISTURE_SD_PCT&lt;/b&gt; (vesipitoisuus, %), &lt;b&gt;FROST_DEPTH_SD_M&lt;/b&gt; ja &lt;b&gt;SNOW_DEPTH_SD_M&lt;/b&gt; (m) ovat normaalijakautuneiden virheiden keskihajonnat jäsentä ja solua kohden, katkaistuna nollaan. Monikanavainen olosuhderasteri on parvi: jäsen i käyttää kanavaa i mod n (esim. 51 sääennusteen jäsentä). &lt;b&gt;SEED&lt;/b&gt;: sama siemenluku antaa saman tuloksen lohkon koosta riippumatta.&lt;/p&gt;&lt;p&gt;P(ei kuljettava) -kartta tyylitellään luokkiin varmasti kuljettava (P ≤ SURE_GO_P, oletus 0.1), epävarma ja varmasti kulkukelvoton (P ≥ SURE_NOGO_P, oletus 0.9), kuten Ilmatieteen laitos kutsuu kulkukelpoisuuden vain, kun 90 % sen ennusteen jäsenistä on samaa mieltä. Anna se reittialgoritmien P_NOGO-syötteeksi MAX_P_NOGO:n kanssa, niin reitit kiertävät epävarmat solut.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../algorithms/trafficabilityrisk.py" line="125"/>
        <source>Members of the ensemble</source>
        <translation>Parven jäsenten määrä</translation>
    </message>
    <message>
        <location filename="../algorithms/trafficabilityrisk.py" line="127"/>
        <source>Random seed</source>
        <translation>Satunnaislukujen siemen</translation>
    </message>
    <message>
        <location filename="../algorithms/trafficabilityrisk.py" line="129"/>
        <source>Draw the soil parameters within their ranges (uniform)</source>
        <translation>Arvo maaparametrit vaihteluväleiltään (tasajakauma)</translation>
    </message>
    <message>
        <location filename="../algorithms/trafficabilityrisk.py" line="133"/>
        <source>Standard deviation of the {0} [{1}]</source>
        <translation>Keskihajonta: {0} [{1}]</translation>
    </message>
    <message>
        <location filename="../algorithms/trafficabilityrisk.py" line="136"/>
        <source>Sure go where P(no-go) ≤ (map style)</source>
        <translation>Varmasti kuljettava, kun P(ei kuljettava) ≤ (karttatyyli)</translation>
    </message>
    <message>
        <location filename="../algorithms/trafficabilityrisk.py" line="139"/>
        <source>Sure no-go where P(no-go) ≥ (map style)</source>
        <translation>Varmasti kulkukelvoton, kun P(ei kuljettava) ≥ (karttatyyli)</translation>
    </message>
    <message>
        <location filename="../algorithms/trafficabilityrisk.py" line="149"/>
        <source>SURE_GO_P must be below SURE_NOGO_P, got {0} and {1}.</source>
        <translation>SURE_GO_P:n on oltava pienempi kuin SURE_NOGO_P, saatiin {0} ja {1}.</translation>
    </message>
    <message>
        <location filename="../algorithms/trafficabilityrisk.py" line="168"/>
        <source>{0} members, seed {1}.</source>
        <translation>{0} jäsentä, siemen {1}.</translation>
    </message>
    <message>
        <location filename="../algorithms/trafficabilityrisk.py" line="169"/>
        <source>Evaluating the members block by block</source>
        <translation>Lasketaan jäsenet lohko kerrallaan</translation>
    </message>
    <message>
        <location filename="../algorithms/trafficabilityrisk.py" line="183"/>
        <source>{0}: {1} bands, an ensemble (member i uses band i mod {1}).</source>
        <translation>{0}: {1} kanavaa, parvi (jäsen i käyttää kanavaa i mod {1}).</translation>
    </message>
    <message>
        <location filename="../algorithms/trafficabilityrisk.py" line="223"/>
        <source>Sure go (P ≤ {0:g}): {1:.1f} %, uncertain: {2:.1f} %, sure no-go (P ≥ {3:g}): {4:.1f} % of the cells.</source>
        <translation>Varmasti kuljettava (P ≤ {0:g}): {1:.1f} %, epävarma: {2:.1f} %, varmasti kulkukelvoton (P ≥ {3:g}): {4:.1f} % soluista.</translation>
    </message>
    <message>
        <location filename="../algorithms/vector_io.py" line="23"/>
        <source>{0}: the vector layer could not be read.</source>
        <translation>{0}: vektoritasoa ei voitu lukea.</translation>
    </message>
    <message>
        <location filename="../algorithms/vector_io.py" line="25"/>
        <source>{0}: the vector layer has no features.</source>
        <translation>{0}: vektoritasolla ei ole kohteita.</translation>
    </message>
    <message>
        <location filename="../algorithms/vector_io.py" line="64"/>
        <source>{0}: the vector layer has no valid CRS.</source>
        <translation>{0}: vektoritasolla ei ole kelvollista koordinaattijärjestelmää.</translation>
    </message>
    <message>
        <location filename="../algorithms/vector_io.py" line="76"/>
        <source>{0}: no polygon with a usable value.</source>
        <translation>{0}: yhdelläkään polygonilla ei ole käyttökelpoista arvoa.</translation>
    </message>
    <message>
        <location filename="../algorithms/wetness.py" line="65"/>
        <source>Depth to water [m]</source>
        <translation>Syvyys veteen [m]</translation>
    </message>
    <message>
        <location filename="../algorithms/wetness.py" line="66"/>
        <source>Depth to water (m)</source>
        <translation>Syvyys veteen (m)</translation>
    </message>
    <message>
        <location filename="../algorithms/wetness.py" line="68"/>
        <source>Contributing area [ha]</source>
        <translation>Valuma-ala [ha]</translation>
    </message>
    <message>
        <location filename="../algorithms/wetness.py" line="69"/>
        <source>Contributing area (ha)</source>
        <translation>Valuma-ala (ha)</translation>
    </message>
    <message>
        <location filename="../algorithms/wetness.py" line="71"/>
        <source>Streams (1 = stream cell)</source>
        <translation>Uomat (1 = uomasolu)</translation>
    </message>
    <message>
        <location filename="../algorithms/wetness.py" line="72"/>
        <source>Streams</source>
        <translation>Uomat</translation>
    </message>
    <message>
        <location filename="../algorithms/wetness.py" line="73"/>
        <source>Soil water content [%] (with soil)</source>
        <translation>Maan vesipitoisuus [%] (maalajin kanssa)</translation>
    </message>
    <message>
        <location filename="../algorithms/wetness.py" line="74"/>
        <source>Soil water content (%)</source>
        <translation>Maan vesipitoisuus (%)</translation>
    </message>
    <message>
        <location filename="../algorithms/wetness.py" line="96"/>
        <source>wetness,depth to water,DTW,flow accumulation,streams,moisture,priority-flood,D8,Metsäkeskus</source>
        <translation>märkyys,syvyys veteen,DTW,valuma-ala,uomat,kosteus,priority-flood,D8,Metsäkeskus</translation>
    </message>
    <message>
        <location filename="../algorithms/wetness.py" line="99"/>
        <source>Wetness from the DEM (depth to water)</source>
        <translation>Märkyys korkeusmallista (syvyys veteen)</translation>
    </message>
    <message>
        <location filename="../algorithms/wetness.py" line="102"/>
        <source>&lt;p&gt;Maps where the ground is wet from the DEM alone, with the cartographic &lt;b&gt;depth to water&lt;/b&gt; (DTW, m) of Murphy et al. (2007, 2009): the height above the nearest stream or water cell along the easiest way there, DTW = Σ slope × step length. Depressions are filled by Priority-Flood + ε (Barnes et al. 2014), flow goes to the steepest of the 8 neighbours (D8), and a cell is a &lt;b&gt;stream&lt;/b&gt; where its contributing area reaches the flow-initiation area. A step between neighbouring cells costs the mean slope (rise/run) of the two cells times the step's horizontal length in metres, as GRASS r.cost does with the slope as friction.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Flow-initiation area&lt;/b&gt; [ha] (STREAM_AREA_HA, default 4 ha): smaller values give more streams and a wetter map. Published best values are about 1–2 ha on till and 8–16 ha on sorted sediments (Ågren et al. 2014). &lt;b&gt;Water polygons&lt;/b&gt; (lakes, rivers) have DTW 0. The DEM must be in a projected CRS (metres); cells on the DEM's edge and next to nodata drain out of the grid.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Outputs&lt;/b&gt;: DTW [m]; contributing area [ha] (the cell itself included); streams (1 = stream cell, 0 = other); with soil, the &lt;b&gt;soil water content&lt;/b&gt; [%] for the cost surface's MOISTURE_RASTER: the soil's natural moisture where DTW ≥ the dry-ground DTW (default 1 m), rising linearly to its wet end at DTW 0: the liquid limit, or, for soils without one, the saturated water content of the soil table's unit weight and natural moisture (never drier than natural).&lt;/p&gt;</source>
        <translation>&lt;p&gt;Kartoittaa maan märkyyden pelkästä korkeusmallista Murphyn ym. (2007, 2009) kartografisella &lt;b&gt;syvyydellä veteen&lt;/b&gt; (DTW, m): korkeus lähimmän uoma- tai vesisolun yläpuolella helpointa reittiä sinne, DTW = Σ kaltevuus × askeleen pituus. Painanteet täytetään Priority-Flood + ε -menetelmällä (Barnes ym. 2014), vesi virtaa jyrkimpään kahdeksasta naapurista (D8), ja solu on &lt;b&gt;uoma&lt;/b&gt;, kun sen valuma-ala saavuttaa uoman alkamisalan. Naapurisolujen välinen askel maksaa solujen keskimääräisen kaltevuuden (nousu/matka) kertaa askeleen vaakapituus metreinä, kuten GRASSin r.cost kaltevuus kitkana.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Uoman alkamisala&lt;/b&gt; [ha] (STREAM_AREA_HA, oletus 4 ha): pienempi arvo antaa enemmän uomia ja märemmän kartan. Julkaistut parhaat arvot ovat noin 1–2 ha moreenilla ja 8–16 ha lajittuneilla maalajeilla (Ågren ym. 2014). &lt;b&gt;Vesialueiden polygoneilla&lt;/b&gt; (järvet, joet) DTW on 0. Korkeusmallin on oltava tasokoordinaatistossa (metrit); korkeusmallin reunan ja nodata-solujen viereiset solut purkavat vetensä hilan ulkopuolelle.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Tulokset&lt;/b&gt;: DTW [m]; valuma-ala [ha] (solu itse mukaan lukien); uomat (1 = uomasolu, 0 = muu); maalajin kanssa &lt;b&gt;maan vesipitoisuus&lt;/b&gt; [%] kustannuspinnan MOISTURE_RASTER-syötteeksi: maalajin luontainen kosteus, kun DTW ≥ kuivan maan DTW (oletus 1 m), nousten lineaarisesti märkään ääripäähänsä, kun DTW on 0: juoksurajaan tai, jos maalajilla ei ole juoksurajaa, kyllästysvesipitoisuuteen, joka lasketaan maalajitaulukon tilavuuspainosta ja luontaisesta kosteudesta (ei koskaan luontaista kuivemmaksi).&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../algorithms/wetness.py" line="119"/>
        <source>&lt;p&gt;&lt;b&gt;Soil&lt;/b&gt; as in the cost surface: a code raster, or polygons with a code field, codes of the soil table or (SOIL_CODE_LIST = metsakeskus) the soil types of the Finnish Forest Centre's stand data (field &lt;code&gt;soiltype&lt;/code&gt;). When the soil polygons have a &lt;code&gt;drainagestate&lt;/code&gt; field (Metsäkeskus ojitustilanne), the drainage state moves the DTW used for the moisture: an undrained mire is at the water table, a drained peatland about 0.4 m drier (resources/metsakeskus_drainage.csv, replaceable as DRAINAGE_TABLE). The DTW output itself is the DEM's.&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Maalaji&lt;/b&gt; kuten kustannuspinnassa: koodirasteri tai polygonit koodikenttineen, maalajitaulukon koodeja tai (SOIL_CODE_LIST = metsakeskus) Suomen metsäkeskuksen kuviotietojen maaperäkoodeja (kenttä &lt;code&gt;soiltype&lt;/code&gt;). Jos maalajipolygoneilla on kenttä &lt;code&gt;drainagestate&lt;/code&gt; (Metsäkeskuksen ojitustilanne), ojitustilanne siirtää kosteuden laskennassa käytettyä DTW:tä: ojittamaton suo on pohjaveden pinnan tasalla, turvekangas noin 0,4 m kuivempi (resources/metsakeskus_drainage.csv, korvattavissa DRAINAGE_TABLE-syötteellä). DTW-tulos itse on korkeusmallin.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../algorithms/wetness.py" line="131"/>
        <source>Flow-initiation area [ha] (1–2 on till, 8–16 on sorted sediments)</source>
        <translation>Uoman alkamisala [ha] (1–2 moreenilla, 8–16 lajittuneilla maalajeilla)</translation>
    </message>
    <message>
        <location filename="../algorithms/wetness.py" line="135"/>
        <source>Water polygons (lakes, rivers): DTW 0</source>
        <translation>Vesialueiden polygonit (järvet, joet): DTW 0</translation>
    </message>
    <message>
        <location filename="../algorithms/wetness.py" line="138"/>
        <source>Depth to water of dry ground [m] (natural moisture from here on)</source>
        <translation>Kuivan maan syvyys veteen [m] (tästä alkaen luontainen kosteus)</translation>
    </message>
    <message>
        <location filename="../algorithms/wetness.py" line="142"/>
        <source>Drainage state table (CSV; default: shipped Metsäkeskus table)</source>
        <translation>Ojitustilannetaulukko (CSV; oletus: mukana tuleva Metsäkeskuksen taulukko)</translation>
    </message>
    <message>
        <location filename="../algorithms/wetness.py" line="158"/>
        <source>DRAINAGE_TABLE: {0}</source>
        <translation>DRAINAGE_TABLE: {0}</translation>
    </message>
    <message>
        <location filename="../algorithms/wetness.py" line="184"/>
        <source>STREAM_AREA_HA = {0:g} ha is outside the usual {1:g} … {2:g} ha (published values 1–16 ha): check the unit (hectares).</source>
        <translation>STREAM_AREA_HA = {0:g} ha on tavallisen välin {1:g} … {2:g} ha ulkopuolella (julkaistut arvot 1–16 ha): tarkista yksikkö (hehtaarit).</translation>
    </message>
    <message>
        <location filename="../algorithms/wetness.py" line="186"/>
        <source>Reading the DEM and the water polygons</source>
        <translation>Korkeusmallin ja vesialueiden lukeminen</translation>
    </message>
    <message>
        <location filename="../algorithms/wetness.py" line="188"/>
        <source>Slope, depressions, D8 flow, streams and depth to water</source>
        <translation>Kaltevuus, painanteet, D8-virtaus, uomat ja syvyys veteen</translation>
    </message>
    <message>
        <location filename="../algorithms/wetness.py" line="196"/>
        <source>Soil water content from the depth to water</source>
        <translation>Maan vesipitoisuus syvyydestä veteen</translation>
    </message>
    <message>
        <location filename="../algorithms/wetness.py" line="204"/>
        <source>OUTPUT_MOISTURE needs soil (SOIL or SOIL_VECTOR): not written.</source>
        <translation>OUTPUT_MOISTURE tarvitsee maalajin (SOIL tai SOIL_VECTOR): ei kirjoitettu.</translation>
    </message>
    <message>
        <location filename="../algorithms/wetness.py" line="206"/>
        <source>Writing the rasters</source>
        <translation>Rasterien kirjoittaminen</translation>
    </message>
    <message>
        <location filename="../algorithms/wetness.py" line="221"/>
        <source>Grid: {0} × {1} cells of {2:g} × {3:g} m; streams from {4:g} ha = {5:.0f} cells.</source>
        <translation>Hila: {0} × {1} solua, solukoko {2:g} × {3:g} m; uomat alkaen {4:g} ha = {5:.0f} solua.</translation>
    </message>
    <message>
        <location filename="../algorithms/wetness.py" line="240"/>
        <source>{0} stream cells ({1:.2f} % of the cells with data); {2:.2f} % of the cells lie in filled depressions.</source>
        <translation>{0} uomasolua ({1:.2f} % soluista, joilla on arvo); {2:.2f} % soluista on täytetyissä painanteissa.</translation>
    </message>
    <message>
        <location filename="../algorithms/wetness.py" line="244"/>
        <source>No cell reaches STREAM_AREA_HA = {0:g} ha: the DTW is measured from nothing (all nodata). Lower STREAM_AREA_HA or give WATER.</source>
        <translation>Yksikään solu ei saavuta arvoa STREAM_AREA_HA = {0:g} ha: DTW:tä ei voi mitata mistään (kaikki nodata). Pienennä STREAM_AREA_HA tai anna WATER.</translation>
    </message>
    <message>
        <location filename="../algorithms/wetness.py" line="263"/>
        <source>{0}: drainage state code(s) {1} in the field '{2}' are not in {3}.</source>
        <translation>{0}: kentän '{2}' ojitustilannekoodeja {1} ei ole taulukossa {3}.</translation>
    </message>
    <message>
        <location filename="../algorithms/wetness.py" line="296"/>
        <source>SOIL_VECTOR has a '{0}' field: the drainage state moves the DTW of the moisture.</source>
        <translation>SOIL_VECTOR-tasolla on kenttä '{0}': ojitustilanne siirtää kosteuden DTW:tä.</translation>
    </message>
    <message>
        <location filename="../algorithms/wetness.py" line="299"/>
        <source>SOIL_VECTOR: non-numeric drainage states: {0}</source>
        <translation>SOIL_VECTOR: ojitustilanteita, jotka eivät ole lukuja: {0}</translation>
    </message>
    <message>
        <location filename="../algorithms/wetness.py" line="300"/>
        <source>SOIL_VECTOR: no polygon with a drainage state.</source>
        <translation>SOIL_VECTOR: yhdelläkään polygonilla ei ole ojitustilannetta.</translation>
    </message>
    <message>
        <location filename="../model/conditions.py" line="71"/>
        <source>Soil water content</source>
        <translation>Maan vesipitoisuus</translation>
    </message>
    <message>
        <location filename="../model/conditions.py" line="74"/>
        <source>Snow depth</source>
        <translation>Lumensyvyys</translation>
    </message>
    <message>
        <location filename="../model/conditions.py" line="78"/>
        <source>Obstacles (summed height per metre travelled)</source>
        <translation>Esteet (yhteenlaskettu korkeus ajettua metriä kohti)</translation>
    </message>
    <message>
        <location filename="../model/conditions.py" line="80"/>
        <source>Highest obstacle</source>
        <translation>Korkein este</translation>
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
    <message>
        <source>&lt;p&gt;Maps where the ground is wet from the DEM alone, with the cartographic &lt;b&gt;depth to water&lt;/b&gt; (DTW, m) of Murphy et al. (2007, 2009): the height above the nearest stream or water cell along the easiest way there, DTW = Σ slope × step length. Depressions are filled by Priority-Flood + ε (Barnes et al. 2014), flow goes to the steepest of the 8 neighbours (D8), and a cell is a &lt;b&gt;stream&lt;/b&gt; where its contributing area reaches the flow-initiation area. A step between neighbouring cells costs the mean slope (rise/run) of the two cells times the step's horizontal length in metres, as GRASS r.cost does with the slope as friction.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Flow-initiation area&lt;/b&gt; [ha] (STREAM_AREA_HA, default 4 ha): smaller values give more streams and a wetter map. Published best values are about 1–2 ha on till and 8–16 ha on sorted sediments (Ågren et al. 2014). &lt;b&gt;Water polygons&lt;/b&gt; (lakes, rivers) have DTW 0. The DEM must be in a projected CRS (metres); cells on the DEM's edge and next to nodata drain out of the grid.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Outputs&lt;/b&gt;: DTW [m]; contributing area [ha] (the cell itself included); streams (1 = stream cell, 0 = other); with soil, the &lt;b&gt;soil water content&lt;/b&gt; [%] for the cost surface's MOISTURE_RASTER: the soil's natural moisture where DTW ≥ the dry-ground DTW (default 1 m), rising linearly to its liquid limit at DTW 0 (soils without a liquid limit keep the natural moisture).&lt;/p&gt;</source>
        <translation type="obsolete">&lt;p&gt;Kartoittaa maan märkyyden pelkästä korkeusmallista Murphyn ym. (2007, 2009) kartografisella &lt;b&gt;syvyydellä veteen&lt;/b&gt; (DTW, m): korkeus lähimmän uoma- tai vesisolun yläpuolella helpointa reittiä sinne, DTW = Σ kaltevuus × askeleen pituus. Painanteet täytetään Priority-Flood + ε -menetelmällä (Barnes ym. 2014), vesi virtaa jyrkimpään kahdeksasta naapurista (D8), ja solu on &lt;b&gt;uoma&lt;/b&gt;, kun sen valuma-ala saavuttaa uoman alkamisalan. Naapurisolujen välinen askel maksaa solujen keskimääräisen kaltevuuden (nousu/matka) kertaa askeleen vaakapituus metreinä, kuten GRASSin r.cost kaltevuus kitkana.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Uoman alkamisala&lt;/b&gt; [ha] (STREAM_AREA_HA, oletus 4 ha): pienempi arvo antaa enemmän uomia ja märemmän kartan. Julkaistut parhaat arvot ovat noin 1–2 ha moreenilla ja 8–16 ha lajittuneilla maalajeilla (Ågren ym. 2014). &lt;b&gt;Vesialueiden polygoneilla&lt;/b&gt; (järvet, joet) DTW on 0. Korkeusmallin on oltava tasokoordinaatistossa (metrit); korkeusmallin reunan ja nodata-solujen viereiset solut purkavat vetensä hilan ulkopuolelle.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Tulokset&lt;/b&gt;: DTW [m]; valuma-ala [ha] (solu itse mukaan lukien); uomat (1 = uomasolu, 0 = muu); maalajin kanssa &lt;b&gt;maan vesipitoisuus&lt;/b&gt; [%] kustannuspinnan MOISTURE_RASTER-syötteeksi: maalajin luontainen kosteus, kun DTW ≥ kuivan maan DTW (oletus 1 m), nousten lineaarisesti juoksurajaan, kun DTW on 0 (maalajit, joilla ei ole juoksurajaa, pitävät luontaisen kosteutensa).&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;Segments&lt;/b&gt; (OUTPUT_SEGMENTS, optional): each route cut into stretches of one dominant force (the largest of |F_G|, rolling, obstacle and snow; without COMPONENTS: slope against F_b, called terrain) and one slope band (cut at −15°, −5°, 5°, 15°); stretches shorter than 50 m join the one before. Fields: route_id (the route's feature), from_m, to_m, length_m (horizontal), slope_deg (mean, signed), lateral_deg (largest), f_slope_kn, f_rolling_kn, f_obstacle_kn, f_snow_kn (means weighted by surface length; F_b split by the COMPONENTS raster of the cost surface, empty without it), f_total_kn = energy / surface length, energy_kj, time_s, speed_m_s, nearest_limit (lateral or power, eq 2.11) and limit_margin (1 − value / limit, 0 = at the limit), dominant, floor_share (share of the length where the floor F_min binds: there f_total exceeds the sum of the forces, elsewhere it equals it) and f_terrain_kn (F_b). The segments' energies and times add up to the route's.&lt;/p&gt;</source>
        <translation type="obsolete">&lt;p&gt;&lt;b&gt;Osuudet&lt;/b&gt; (OUTPUT_SEGMENTS, valinnainen): kukin reitti jaettuna osuuksiin, joilla on yksi hallitseva voima (suurin arvoista |F_G|, vierintä, esteet ja lumi; ilman COMPONENTS-rasteria: kaltevuus F_b:tä vastaan, nimellä terrain) ja yksi kaltevuusluokka (rajat −15°, −5°, 5°, 15°); alle 50 m:n osuudet liitetään edelliseen. Kentät: route_id (reitin kohde), from_m, to_m, length_m (vaakasuora), slope_deg (keskiarvo, etumerkillinen), lateral_deg (suurin), f_slope_kn, f_rolling_kn, f_obstacle_kn, f_snow_kn (pintapituudella painotetut keskiarvot; F_b jaettuna kustannuspinnan COMPONENTS-rasterin mukaan, tyhjä ilman sitä), f_total_kn = energia / pintapituus, energy_kj, time_s, speed_m_s, nearest_limit (lateral tai power, yhtälö 2.11) ja limit_margin (1 − arvo / raja, 0 = rajalla), dominant, floor_share (pituuden osuus, jolla alaraja F_min määrää: siellä f_total ylittää voimien summan, muualla se on yhtä suuri) ja f_terrain_kn (F_b). Osuuksien energiat ja ajat summautuvat reitin arvoiksi.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>{0}: soil code(s) not in the soil table {1}: {2}. Add them to a copy of soils.csv and give it as SOIL_TABLE, or check SOIL_CODE_LIST.</source>
        <translation type="obsolete">{0}: maalajikoodeja puuttuu maalajitaulukosta {1}: {2}. Lisää ne soils.csv-tiedoston kopioon ja anna se SOIL_TABLE-syötteenä, tai tarkista SOIL_CODE_LIST.</translation>
    </message>
    <message>
        <source>&lt;p&gt;The cheapest route of the machine across the terrain (§7): every move to one of the 8 neighbours (or 16 with knight moves) is priced in its direction of travel. For a move a→b: surface distance &lt;b&gt;s = √(h² + Δz²)&lt;/b&gt; [m]; along-move slope α → slope resistance &lt;b&gt;F_G = μ_G(α)·W&lt;/b&gt; (table 3.1, gentle downhill expulsive) [kN]; &lt;b&gt;F = F_G + ½(F_b(a) + F_b(b))&lt;/b&gt;, at least F_min = 0.015·W (paved road) [kN]; &lt;b&gt;energy = s·F&lt;/b&gt; [kJ] or &lt;b&gt;time = s / v&lt;/b&gt; [s] with v = min(v_max, P_net/F) [m/s]; both multiplied by the mean coefficient of disadvantage of a and b (≥ 0.1).&lt;/p&gt;&lt;p&gt;&lt;b&gt;No-go moves&lt;/b&gt;: a lateral inclination across the move above the limit (default 8.5°) at a or at b; P_net/F below 0.1 m/s (eq 2.11); a no-go cell (resistance nodata, DEM nodata, forbidden disadvantage) at a, at b, or — for diagonal and knight moves — in a cell the move passes, so a forbidden line is never jumped.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Inputs&lt;/b&gt;: DEM in a projected CRS (metres; a geographic DEM is refused); RESISTANCE = the Cost surface output F_b [kN], nodata = no-go; optional DISADVANTAGE raster (Cost surface diagnostic, nodata = forbidden). Rasters are aligned to the DEM grid with GDAL (nearest). Start and end points in any CRS are reprojected.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Routes&lt;/b&gt;: each start gets the cheapest route to any end (one exact search from all ends over the reversed moves), or with &lt;i&gt;route to every end&lt;/i&gt; one route per start and end. OUTPUT_ROUTES attributes: start_id, end_id (feature ids), cost (kJ or s, with disadvantage), length_m (horizontal), surface_length_m, energy_kj (Σ s·F), time_s (Σ s/v), max_slope_deg (largest |α|), max_lateral_deg, mean_speed_m_s (surface length / time), status (ok/error) and message (why a start has no route: outside the DEM, on nodata, in a no-go cell, or no route possible).&lt;/p&gt;&lt;p&gt;&lt;b&gt;Rasters&lt;/b&gt;: OUTPUT_ACCUMULATED = cost of the cheapest route from each cell to the nearest end (nodata where no route); OUTPUT_BACKLINK = direction code of the first move of that route (0 E, 1 NE, 2 N, 3 NW, 4 W, 5 SW, 6 S, 7 SE; knight moves 8 ENE, 9 NNE, 10 NNW, 11 WNW, 12 WSW, 13 SSW, 14 SSE, 15 ESE; −1 at the ends and where no route).&lt;/p&gt;</source>
        <translation type="obsolete">&lt;p&gt;Koneen edullisin reitti maaston poikki (§7): jokainen siirtymä yhteen 8 naapurista (tai 16:sta ratsun siirroin) hinnoitellaan ajosuunnassaan. Siirtymälle a→b: pintamatka &lt;b&gt;s = √(h² + Δz²)&lt;/b&gt; [m]; kaltevuus siirtymän suunnassa α → kaltevuusvastus &lt;b&gt;F_G = μ_G(α)·W&lt;/b&gt; (taulukko 3.1, loiva alamäki työntää) [kN]; &lt;b&gt;F = F_G + ½(F_b(a) + F_b(b))&lt;/b&gt;, vähintään F_min = 0,015·W (päällystetty tie) [kN]; &lt;b&gt;energia = s·F&lt;/b&gt; [kJ] tai &lt;b&gt;aika = s / v&lt;/b&gt; [s], missä v = min(v_max, P_net/F) [m/s]; molemmat kerrotaan a:n ja b:n haittakertoimien keskiarvolla (≥ 0,1).&lt;/p&gt;&lt;p&gt;&lt;b&gt;Ajokelvottomat siirtymät&lt;/b&gt;: sivukaltevuus siirtymän poikki yli rajan (oletus 8,5°) a:ssa tai b:ssä; P_net/F alle 0,1 m/s (kaava 2.11); ajokelvoton solu (kulkuvastus nodata, korkeusmalli nodata, kielletty haitta) a:ssa, b:ssä tai — vino- ja ratsusiirroilla — solussa, jonka kautta siirtymä kulkee, joten kiellettyä viivaa ei koskaan ylitetä hypäten.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Syötteet&lt;/b&gt;: korkeusmalli tasokoordinaatistossa (metrit; maantieteellinen korkeusmalli hylätään); RESISTANCE = Kustannuspinnan tulos F_b [kN], nodata = ajokelvoton; valinnainen DISADVANTAGE-rasteri (Kustannuspinnan diagnostiikka, nodata = kielletty). Rasterit sovitetaan korkeusmallin hilaan GDALilla (lähin naapuri). Minkä tahansa koordinaattijärjestelmän lähtö- ja loppupisteet projisoidaan.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Reitit&lt;/b&gt;: jokainen lähtöpiste saa edullisimman reitin mihin tahansa loppupisteeseen (yksi tarkka haku kaikista loppupisteistä käännettyjä siirtymiä pitkin), tai valinnalla &lt;i&gt;reitti jokaiseen loppupisteeseen&lt;/i&gt; yhden reitin jokaista lähtö- ja loppupistettä kohti. OUTPUT_ROUTES-ominaisuustiedot: start_id, end_id (kohteiden id:t), cost (kJ tai s, haitta mukana), length_m (vaakapituus), surface_length_m, energy_kj (Σ s·F), time_s (Σ s/v), max_slope_deg (suurin |α|), max_lateral_deg, mean_speed_m_s (pintapituus / aika), status (ok/error) ja message (miksi lähtöpisteellä ei ole reittiä: korkeusmallin ulkopuolella, nodata-solussa, ajokelvottomassa solussa tai reitti mahdoton).&lt;/p&gt;&lt;p&gt;&lt;b&gt;Rasterit&lt;/b&gt;: OUTPUT_ACCUMULATED = kunkin solun edullisimman reitin kustannus lähimpään loppupisteeseen (nodata, jos reittiä ei ole); OUTPUT_BACKLINK = reitin ensimmäisen siirtymän suuntakoodi (0 E, 1 NE, 2 N, 3 NW, 4 W, 5 SW, 6 S, 7 SE; ratsun siirrot 8 ENE, 9 NNE, 10 NNW, 11 WNW, 12 WSW, 13 SSW, 14 SSE, 15 ESE; −1 loppupisteissä ja missä reittiä ei ole).&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;For every tree stand (§4) the cheapest off-road route of the machine from the stand's haulage centre to the nearest reachable road cell (§5), on the cost surface of §7: moves priced by the route model of &lt;i&gt;Optimal route&lt;/i&gt; (slope resistance of table 3.1 in the direction of travel, F_b of the cells, lateral-inclination and power go/no-go per move).&lt;/p&gt;&lt;p&gt;One multi-source search runs from all road cells on the reversed graph, so each stand's cost is exact for travel &lt;b&gt;from the stand to the road&lt;/b&gt;, and the run time hardly grows with the number of stands.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Inputs&lt;/b&gt;: stand polygons (optional id field and volume/weight field), road lines with an optional filter expression for the roads that can take a landing (e.g. &lt;code&gt;"road_class" &amp;gt;= 5&lt;/code&gt;), the DEM (projected CRS), the RESISTANCE raster of &lt;i&gt;Cost surface&lt;/i&gt; (F_b, kN; nodata = no-go) and optionally its coefficient of disadvantage raster and its reason raster (to say why a stand's centre is no-go). The graphical-modeller model &lt;i&gt;Stands to road with season&lt;/i&gt; chains wetness and frost depth → cost surface → this algorithm.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Haulage centre&lt;/b&gt;: the polygon centroid (may fall outside a concave stand), a point guaranteed on the polygon, or the mean of the stand's cells weighted by the VOLUME_RASTER (m³/ha) — by cell area, i.e. the mean of the cell centres, when no volume raster is given.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Outputs&lt;/b&gt;: routes (one line per reachable stand, with the attributes of &lt;i&gt;Optimal route&lt;/i&gt;), the stands with forwarding distance (horizontal route length, m), surface distance, cost, energy, time, reachable yes/no and the reason, and the landings (one point per road cell that receives stands, with the number of stands, their ids, their summed weight and the road's attributes). Invalid geometries are repaired; multipart stands are one stand.&lt;/p&gt;</source>
        <translation type="obsolete">&lt;p&gt;Jokaiselle metsikkökuviolle (§4) koneen edullisin maastoreitti kuvion kuljetuskeskipisteestä lähimpään saavutettavaan tiesoluun (§5) §7:n kustannuspinnalla: siirtymät hinnoitellaan &lt;i&gt;Optimaalisen reitin&lt;/i&gt; reittimallilla (taulukon 3.1 kaltevuusvastus ajosuunnassa, solujen F_b, sivukaltevuuden ja tehon ajettavuusehdot siirtymittäin).&lt;/p&gt;&lt;p&gt;Yksi monilähdehaku lähtee kaikista tiesoluista käännetyssä verkossa, joten kunkin kuvion kustannus on tarkka ajolle &lt;b&gt;kuviolta tielle&lt;/b&gt;, eikä ajoaika juuri kasva kuvioiden määrän mukana.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Syötteet&lt;/b&gt;: kuviopolygonit (valinnainen tunnuskenttä ja tilavuus-/painokenttä), tieviivat ja valinnainen suodatinlauseke teille, joille voi tehdä varastopaikan (esim. &lt;code&gt;"road_class" &amp;gt;= 5&lt;/code&gt;), korkeusmalli (tasokoordinaatisto), &lt;i&gt;Kustannuspinnan&lt;/i&gt; RESISTANCE-rasteri (F_b, kN; nodata = ajokelvoton) ja valinnaisesti sen haittakerroinrasteri ja syyrasteri (kertomaan, miksi kuvion keskipiste on ajokelvoton). Graafisen mallintajan malli &lt;i&gt;Stands to road with season&lt;/i&gt; ketjuttaa märkyys ja roudan syvyys → kustannuspinta → tämä algoritmi.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Kuljetuskeskipiste&lt;/b&gt;: polygonin painopiste (voi osua koveran kuvion ulkopuolelle), polygonin sisällä varmasti oleva piste tai kuvion solujen keskiarvo VOLUME_RASTER-rasterin (m³/ha) tilavuuksilla painotettuna — ilman tilavuusrasteria solujen pinta-alalla eli solujen keskipisteiden keskiarvo.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Tulokset&lt;/b&gt;: reitit (yksi viiva saavutettavaa kuviota kohti &lt;i&gt;Optimaalisen reitin&lt;/i&gt; ominaisuustiedoin), kuviot kuljetusmatkoineen (reitin vaakapituus, m), pintamatka, kustannus, energia, aika, saavutettavuus kyllä/ei ja syy, sekä varastopaikat (yksi piste jokaista kuvioita vastaanottavaa tiesolua kohti: kuvioiden määrä, niiden tunnukset, yhteenlaskettu paino ja tien ominaisuustiedot). Virheelliset geometriat korjataan; moniosainen kuvio on yksi kuvio.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;For every tree stand (§4) the cheapest off-road route of the machine from the stand's haulage centre to the nearest reachable road cell (§5), on the cost surface of §7: moves priced by the route model of &lt;i&gt;Optimal route&lt;/i&gt; (slope resistance of table 3.1 in the direction of travel, F_b of the cells, lateral-inclination and power go/no-go per move).&lt;/p&gt;&lt;p&gt;One multi-source search runs from all road cells on the reversed graph, so each stand's cost is exact for travel &lt;b&gt;from the stand to the road&lt;/b&gt;, and the run time hardly grows with the number of stands.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Inputs&lt;/b&gt;: stand polygons (optional id field and volume/weight field), road lines with an optional filter expression for the roads that can take a landing (e.g. &lt;code&gt;"road_class" &amp;gt;= 5&lt;/code&gt;), the DEM (projected CRS), the RESISTANCE raster of &lt;i&gt;Cost surface&lt;/i&gt; (F_b, kN; nodata = no-go) and optionally its coefficient of disadvantage raster and its reason raster (to say why a stand's centre is no-go). The graphical-modeller model &lt;i&gt;Stands to road with season&lt;/i&gt; chains frost depth → cost surface → this algorithm.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Haulage centre&lt;/b&gt;: the polygon centroid (may fall outside a concave stand), a point guaranteed on the polygon, or the mean of the stand's cells weighted by the VOLUME_RASTER (m³/ha) — by cell area, i.e. the mean of the cell centres, when no volume raster is given.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Outputs&lt;/b&gt;: routes (one line per reachable stand, with the attributes of &lt;i&gt;Optimal route&lt;/i&gt;), the stands with forwarding distance (horizontal route length, m), surface distance, cost, energy, time, reachable yes/no and the reason, and the landings (one point per road cell that receives stands, with the number of stands, their ids, their summed weight and the road's attributes). Invalid geometries are repaired; multipart stands are one stand.&lt;/p&gt;</source>
        <translation type="obsolete">&lt;p&gt;Jokaiselle metsikkökuviolle (§4) koneen edullisin maastoreitti kuvion kuljetuskeskipisteestä lähimpään saavutettavaan tiesoluun (§5) §7:n kustannuspinnalla: siirtymät hinnoitellaan &lt;i&gt;Optimaalisen reitin&lt;/i&gt; reittimallilla (taulukon 3.1 kaltevuusvastus ajosuunnassa, solujen F_b, sivukaltevuuden ja tehon ajettavuusehdot siirtymittäin).&lt;/p&gt;&lt;p&gt;Yksi monilähdehaku lähtee kaikista tiesoluista käännetyssä verkossa, joten kunkin kuvion kustannus on tarkka ajolle &lt;b&gt;kuviolta tielle&lt;/b&gt;, eikä ajoaika juuri kasva kuvioiden määrän mukana.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Syötteet&lt;/b&gt;: kuviopolygonit (valinnainen tunnuskenttä ja tilavuus-/painokenttä), tieviivat ja valinnainen suodatinlauseke teille, joille voi tehdä varastopaikan (esim. &lt;code&gt;"road_class" &amp;gt;= 5&lt;/code&gt;), korkeusmalli (tasokoordinaatisto), &lt;i&gt;Kustannuspinnan&lt;/i&gt; RESISTANCE-rasteri (F_b, kN; nodata = ajokelvoton) ja valinnaisesti sen haittakerroinrasteri ja syyrasteri (kertomaan, miksi kuvion keskipiste on ajokelvoton). Graafisen mallintajan malli &lt;i&gt;Stands to road with season&lt;/i&gt; ketjuttaa roudan syvyys → kustannuspinta → tämä algoritmi.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Kuljetuskeskipiste&lt;/b&gt;: polygonin painopiste (voi osua koveran kuvion ulkopuolelle), polygonin sisällä varmasti oleva piste tai kuvion solujen keskiarvo VOLUME_RASTER-rasterin (m³/ha) tilavuuksilla painotettuna — ilman tilavuusrasteria solujen pinta-alalla eli solujen keskipisteiden keskiarvo.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Tulokset&lt;/b&gt;: reitit (yksi viiva saavutettavaa kuviota kohti &lt;i&gt;Optimaalisen reitin&lt;/i&gt; ominaisuustiedoin), kuviot kuljetusmatkoineen (reitin vaakapituus, m), pintamatka, kustannus, energia, aika, saavutettavuus kyllä/ei ja syy, sekä varastopaikat (yksi piste jokaista kuvioita vastaanottavaa tiesolua kohti: kuvioiden määrä, niiden tunnukset, yhteenlaskettu paino ja tien ominaisuustiedot). Virheelliset geometriat korjataan; moniosainen kuvio on yksi kuvio.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;Frost and thaw depth on the soil grid for one day, from the paper's Weather object (§6): Stefan's formula z = k·√F (eq 6.1, z in cm, F in °C·h, k of table 6.1 from the soil table's &lt;code&gt;stefan_k&lt;/code&gt;), the snow insulation coefficient F_mod = a·F (eq 6.2, table 6.2, linear between rows) and the thaw depth d = 1.1·√P (eq 6.3, P = positive degree-hours).&lt;/p&gt;&lt;p&gt;&lt;b&gt;Weather input&lt;/b&gt;, one of:&lt;ul&gt;&lt;li&gt;&lt;b&gt;TEMPERATURES&lt;/b&gt;: a table layer or CSV file with one row per day: date (yyyy-mm-dd), daily mean air temperature (°C) and optionally snow depth (m). Column names in DATE_FIELD, TEMP_FIELD, SNOW_FIELD (defaults date, temp_c, snow_m). Dates must be sorted and consecutive, every temperature present; empty snow cells are interpolated. &lt;b&gt;DATE&lt;/b&gt; is the day evaluated (default: the last day). Cold content F sums 24·|T| over the frost days from the first row; warm days build the thaw sum P, which frost days refreeze.&lt;/li&gt;&lt;li&gt;&lt;b&gt;COLD_CONTENT_CH&lt;/b&gt; (°C·h, bare ground) and/or a &lt;b&gt;COLD_CONTENT_RASTER&lt;/b&gt;: no thaw.&lt;/li&gt;&lt;/ul&gt;&lt;/p&gt;&lt;p&gt;&lt;b&gt;Snow&lt;/b&gt;: SNOW_DEPTH_RASTER (m, per cell) wins over the series' snow column, which wins over SNOW_DEPTH_M.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Outputs&lt;/b&gt; (float32 GeoTIFF on the soil grid, m, nodata where the soil is unknown):&lt;ul&gt;&lt;li&gt;&lt;b&gt;OUTPUT_FROST_DEPTH&lt;/b&gt;: frost that bears, for the cost surface's FROST_DEPTH_RASTER — the Stefan frost depth while the surface is frozen, 0 once the surface has thawed (a thawed, over-saturated layer on frozen ground gives no pressure-spreading plate, §6.1);&lt;/li&gt;&lt;li&gt;&lt;b&gt;OUTPUT_THAW_DEPTH&lt;/b&gt;: thawed surface layer;&lt;/li&gt;&lt;li&gt;OUTPUT_FROST_FRONT (optional): the depth of the frost front k·√F_mod whatever the thaw.&lt;/li&gt;&lt;/ul&gt;The season table (CSV) gives per soil class and day the cold content (snow-modified), frost depth (front), thaw depth, thaw sum and bearing frost; the HTML report charts it.&lt;/p&gt;&lt;p&gt;Soil: SOIL raster (its grid is used) or SOIL_VECTOR polygons + SOIL_FIELD, rasterized on GRID (e.g. the DEM of the cost surface) or at CELL_SIZE over the polygons.&lt;/p&gt;</source>
        <translation type="obsolete">&lt;p&gt;Roudan ja sulamisen syvyys maalajihilalla yhtenä päivänä mallin Sää-oliosta (§6): Stefanin kaava z = k·√F (kaava 6.1, z cm, F °C·h, taulukon 6.1 k maalajitaulukon sarakkeesta &lt;code&gt;stefan_k&lt;/code&gt;), lumen eristävyyskerroin F_mod = a·F (kaava 6.2, taulukko 6.2, rivien välillä lineaarisesti) ja sulamissyvyys d = 1,1·√P (kaava 6.3, P = positiiviset astetunnit).&lt;/p&gt;&lt;p&gt;&lt;b&gt;Säätieto&lt;/b&gt;, yksi seuraavista:&lt;ul&gt;&lt;li&gt;&lt;b&gt;TEMPERATURES&lt;/b&gt;: taulukkotaso tai CSV-tiedosto, jossa on rivi päivää kohti: päivämäärä (vvvv-kk-pp), vuorokauden keskilämpötila (°C) ja valinnaisesti lumensyvyys (m). Sarakkeiden nimet annetaan parametreissa DATE_FIELD, TEMP_FIELD, SNOW_FIELD (oletukset date, temp_c, snow_m). Päivämäärien on oltava järjestyksessä ja peräkkäisiä ja jokaisen lämpötilan annettu; tyhjät lumisolut interpoloidaan. &lt;b&gt;DATE&lt;/b&gt; on arvioitava päivä (oletus: viimeinen päivä). Pakkassumma F summaa 24·|T| pakkaspäiviltä ensimmäisestä rivistä alkaen; lämpimät päivät kerryttävät sulamissummaa P, jonka pakkaspäivät jäädyttävät takaisin.&lt;/li&gt;&lt;li&gt;&lt;b&gt;COLD_CONTENT_CH&lt;/b&gt; (°C·h, paljas maa) ja/tai &lt;b&gt;COLD_CONTENT_RASTER&lt;/b&gt;: ei sulamista.&lt;/li&gt;&lt;/ul&gt;&lt;/p&gt;&lt;p&gt;&lt;b&gt;Lumi&lt;/b&gt;: SNOW_DEPTH_RASTER (m, soluittain) ohittaa sarjan lumisarakkeen, joka ohittaa arvon SNOW_DEPTH_M.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Tulokset&lt;/b&gt; (float32-GeoTIFF maalajihilalla, m, nodata missä maalaji on tuntematon):&lt;ul&gt;&lt;li&gt;&lt;b&gt;OUTPUT_FROST_DEPTH&lt;/b&gt;: kantava routa kustannuspinnan FROST_DEPTH_RASTER-syötteeksi — Stefanin roudan syvyys niin kauan kuin pinta on jäässä, 0 kun pinta on sulanut (jäätyneen maan päällä oleva sulanut, vedellä kyllästynyt kerros ei muodosta painetta jakavaa laattaa, §6.1);&lt;/li&gt;&lt;li&gt;&lt;b&gt;OUTPUT_THAW_DEPTH&lt;/b&gt;: sulanut pintakerros;&lt;/li&gt;&lt;li&gt;OUTPUT_FROST_FRONT (valinnainen): routarajan syvyys k·√F_mod sulamisesta riippumatta.&lt;/li&gt;&lt;/ul&gt;Kausitaulukko (CSV) antaa maalajiluokittain ja päivittäin pakkassumman (lumella korjattu), roudan syvyyden (routaraja), sulamissyvyyden, sulamissumman ja kantavan roudan; HTML-raportti piirtää sen kaaviona.&lt;/p&gt;&lt;p&gt;Maalaji: SOIL-rasteri (sen hilaa käytetään) tai SOIL_VECTOR-polygonit ja SOIL_FIELD, rasteroituna hilalle GRID (esim. kustannuspinnan korkeusmalli) tai solukoolla CELL_SIZE polygonien alueelle.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>start {0}</source>
        <translation type="obsolete">lähtöpiste {0}</translation>
    </message>
    <message>
        <source>end {0}</source>
        <translation type="obsolete">loppupiste {0}</translation>
    </message>
    <message>
        <source>row {0} ({1}): '{2}' is not a number</source>
        <translation type="obsolete">rivi {0} ({1}): '{2}' ei ole luku</translation>
    </message>
    <message>
        <source>Soil code(s) not in the soil table {0}: {1}. Add them to a copy of soils.csv and give it as SOIL_TABLE.</source>
        <translation type="obsolete">Maalajikoodeja puuttuu maalajitaulukosta {0}: {1}. Lisää ne soils.csv-tiedoston kopioon ja anna se SOIL_TABLE-syötteenä.</translation>
    </message>
    <message>
        <source>SOIL: soil code(s) not in the soil table {0}: {1}. Add them to a copy of soils.csv and give it as SOIL_TABLE.</source>
        <translation type="obsolete">SOIL: maalajikoodeja puuttuu maalajitaulukosta {0}: {1}. Lisää ne soils.csv-tiedoston kopioon ja anna se SOIL_TABLE-syötteenä.</translation>
    </message>
    <message>
        <source>OUTPUT: the output layer could not be created.</source>
        <translation type="obsolete">OUTPUT: tulostasoa ei voitu luoda.</translation>
    </message>
    <message>
        <source>MACHINE_FILE: {0}</source>
        <translation type="obsolete">MACHINE_FILE: {0}</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Machine&lt;/h3&gt;&lt;p&gt;Pick a &lt;b&gt;preset&lt;/b&gt;, or a &lt;b&gt;machine file&lt;/b&gt; (JSON written by &lt;i&gt;Machine report&lt;/i&gt;), then override any value: masses in kg, tyre breadth and diameter in m, inflation pressure in kPa, engine power in kW (DIN or SAE rating). Values left empty come from the preset or file. Tyre, pressure and wheel values apply to both bogies. An unloaded machine (harvester) carries no load.&lt;/p&gt;&lt;p&gt;Presets:&lt;br&gt;{0}&lt;/p&gt;</source>
        <translation type="obsolete">&lt;h3&gt;Kone&lt;/h3&gt;&lt;p&gt;Valitse &lt;b&gt;konemalli&lt;/b&gt; tai &lt;b&gt;konetiedosto&lt;/b&gt; (JSON, jonka &lt;i&gt;Koneraportti&lt;/i&gt; kirjoittaa) ja muuta tarvittaessa mitä tahansa arvoa: massat kg, renkaan leveys ja halkaisija m, täyttöpaine kPa, moottorin teho kW (DIN- tai SAE-teho). Tyhjiksi jätetyt arvot tulevat konemallista tai tiedostosta. Rengas-, paine- ja pyöräarvot koskevat molempia telejä. Kuormaamaton kone (hakkuukone) ei kanna kuormaa.&lt;/p&gt;&lt;p&gt;Konemallit:&lt;br&gt;{0}&lt;/p&gt;</translation>
    </message>
</context>
</TS>
