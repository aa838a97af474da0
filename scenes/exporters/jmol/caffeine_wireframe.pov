// ******************************************************
// Created by Jmol 14.32.83  2023-01-07 08:24
//
// This script was generated on Thu, 17 Dec 2026 22:08:47 +0000
// ******************************************************

/****** Jmol Embedded Script **** 
# Jmol state version 14.32.83  2023-01-07 08:24;

function _setWindowState() {
# preferredWidthHeight -1 -1;
# width -1;
# height -1;
  stateVersion = 1432083;
  background [x000000];
  axis1Color = "[xff0000]";
  axis2Color = "[x008000]";
  axis3Color = "[x0000ff]";
  set ambientPercent 45;
  set diffusePercent 84;
  set specular true;
  set specularPercent 22;
  set specularPower 40;
  set specularExponent 6;
  set celShading false;
  set celShadingPower 10;
  set zShadePower 3;
}

function _setFileState() {

  set allowEmbeddedScripts false;
  set appendNew true;
  set appletProxy "";
  set applySymmetryToBonds false;
  set autoBond true;
  set bondRadiusMilliAngstroms 150;
  set bondTolerance 0.45;
  set defaultLattice {0.0 0.0 0.0};
  set defaultLoadFilter "";
  set defaultLoadScript "";
  set defaultStructureDssp true;
  set defaultVDW Auto;
  set forceAutoBond false;
  #set defaultDirectory "/work/wt-me/scenes/exporters/jmol";
  #set loadFormat "https://files.rcsb.org/download/%FILE.pdb";
  #set loadLigandFormat "https://files.rcsb.org/ligands/download/%FILE.cif";
  #set smilesUrlFormat "https://cactus.nci.nih.gov/chemical/structure/%FILE/file?format=sdf&get3d=true";
  #set nihResolverFormat "https://cactus.nci.nih.gov/chemical/structure";
  #set pubChemFormat "https://pubchem.ncbi.nlm.nih.gov/rest/pug/compound/%FILE/SDF?record_type=3d";
  set bondingVersion 0;
  set legacyAutoBonding false;
  set legacyAutoBonding false;
  set legacyHAddition false;
  set legacyJavaFloat false;
  set minBondDistance 0.4;
  set minimizationCriterion  0.001;
  set minimizationSteps  100;
  set multipleBondBananas false;
  set pdbAddHydrogens false;
  set pdbGetHeader false;
  set pdbSequential false;
  set percentVdwAtom 23;
  set smallMoleculeMaxAtoms 40000;
  set smartAromatic true;
  load /*file*/"./caffeine.xyz";

}

function _setParameterState() {

   set defaultanglelabel "%VALUE %UNITS";
   set defaultcolorscheme "jmol";
   set defaultdistancelabel "%VALUE %UNITS";
   set defaultdrawarrowscale 0.5;
   set defaultlabelpdb "%m%r";
   set defaultlabelxyz "%a";
   set defaultlattice "{0 0 0}";
   set defaultloadfilter "";
   set defaultloadscript "";
   set defaulttorsionlabel "%VALUE %UNITS";
   set defaulttranslucent 0.5;
   set defaultvdw "Auto";
  set allowembeddedscripts true;
  set allowmoveatoms false;
  set allowrotateselected false;
  set animationmode "once";
  set appletproxy "";
  set applysymmetrytobonds false;
  set atomtypes "";
  set autobond true;
  set autofps false;
  set axes window;
  set axesmode 0;
  set axesoffset 0.0;
  set axesscale 2.0;
  set bondmodeor false;
  set bondradiusmilliangstroms 150;
  set bondtolerance 0.45;
  set cartoonbaseedges false;
  set cartoonblockheight 0.5;
  set cartoonblocks false;
  set cartoonfancy false;
  set cartoonladders false;
  set cartoonrockets false;
  set cartoonsteps false;
  set chaincasesensitive false;
  set dataseparator "~~~";
  set defaultstructuredssp true;
  set delaymaximumms 0;
  set dipolescale 1.0;
  set disablepopupmenu false;
  set displaycellparameters true;
  set dotdensity 3;
  set dotscale 1;
  set dotsselectedonly false;
  set dotsurface true;
  set doubleprecision false;
  set dragselected false;
  set drawfontsize 16.0;
  set drawhover false;
  set dsspcalculatehydrogenalways true;
  set ellipsoidarcs false;
  set ellipsoidarrows false;
  set ellipsoidaxes false;
  set ellipsoidaxisdiameter 0.02;
  set ellipsoidball true;
  set ellipsoiddotcount 200;
  set ellipsoiddots false;
  set ellipsoidfill false;
  set energyunits "kJ";
  set forceautobond false;
  set gestureswipefactor 1.0;
  set greyscalerendering false;
  set hbondhxdistancemaximum 2.5;
  set hbondsbackbone false;
  set hbondsrasmol true;
  set hbondssolid false;
  set helixstep 1;
  set helppath "https://chemapps.stolaf.edu/jmol/docs/index.htm";
  set hermitelevel 0;
  set hiddenlinesdashed false;
  set hidenameinpopup false;
  set hidenavigationpoint false;
  set highresolution false;
  set hoverdelay 0.5;
  set infofontsize 20;
  set isosurfacekey false;
  set isosurfacepropertysmoothing true;
  set isosurfacepropertysmoothingpower 7;
  set justifymeasurements false;
  set labelpointerwidth 2;
  set loadatomdatatolerance 0.01;
  set measureallmodels false;
  set measurementlabels true;
  set meshscale 1;
  set messagestylechime false;
  set minbonddistance 0.4;
  set minimizationcriterion 0.001;
  set minimizationrefresh true;
  set minimizationsilent false;
  set minimizationsteps 100;
  set minpixelselradius 6;
  set modulationscale 1.0;
  set monitorenergy false;
  set multiplebondbananas false;
  set multiplebondradiusfactor 0.0;
  set multiplebondspacing -1.0;
  set navigationperiodic false;
  set navigationspeed 5.0;
  set nbocharges true;
  set nmrpredictformat "https://www.nmrdb.org/service/predictor?POST?molfile=";
  set nmrurlformat "https://www.nmrdb.org/new_predictor?POST?molfile=";
  set partialdots false;
  set particleradius 20.0;
  set pdbaddhydrogens false;
  set pdbgetheader false;
  set pdbsequential false;
  set percentvdwatom 23;
  set pickingspinrate 10;
  set propertyatomnumbercolumncount 0;
  set propertyatomnumberfield 0;
  set propertydatacolumncount 0;
  set propertydatafield 0;
  set quaternionframe "p";
  set rangeselected false;
  set ribbonaspectratio 16;
  set ribbonborder false;
  set rocketbarrels false;
  set sheetsmoothing 1.0;
  set showhiddenselectionhalos false;
  set showhydrogens true;
  set showmeasurements true;
  set showmodulationvectors false;
  set showmultiplebonds true;
  set shownavigationpointalways false;
  set showunitcelldetails true;
  set slabbyatom false;
  set slabbymolecule false;
  set smallmoleculemaxatoms 40000;
  set smartaromatic true;
  set solventprobe false;
  set solventproberadius 1.2;
  set ssbondsbackbone false;
  set starwidth 0.05;
  set stereodegrees -5;
  set strandcountformeshribbon 7;
  set strandcountforstrands 5;
  set strutdefaultradius 0.3;
  set strutlengthmaximum 7.0;
  set strutsmultiple false;
  set strutspacing 6;
  set tracealpha true;
  set translucent true;
  set twistedsheets false;
  set usenumberlocalization true;
  set vectorscale 1.0;
  set vectorscentered false;
  set vectorsymmetry false;
  set vectortrail 0;
  set vibrationscale 1.0;
  set waitformoveto true;
  set wireframerotation false;
  set zdepth 0;
  set zoomheight false;
  set zoomlarge true;
  set zslab 50;

}

function _setModelState() {

  select ({0:23});
  Spacefill 0.0;
  select BONDS ({0:24});
  wireframe 0.05;


  frank on;
  font frank 16.0 SansSerif Plain;
  select *;
  set fontScaling false;

}

function _setPerspectiveState() {
  set perspectiveModel 11;
  set scaleAngstromsPerInch 0.0;
  set perspectiveDepth true;
  set visualRange 5.0;
  set cameraDepth 3.0;
  boundbox corners {-4.24953 -3.1536798 -0.89532995} {3.0520897 3.17375 0.9562} # volume = 85.54158;
  center {-0.59871995 0.010034919 0.030435026};
   moveto -1.0 {0 0 1 0} 100.0 0.0 0.0 {-0.59871995 0.010034919 0.030435026} 5.5203876 {0 0 0} 0 0 0 3.0 0.0 0.0;
  save orientation "default";
  moveto 0.0 {0 0 1 0} 100.0 0.0 0.0 {-0.59871995 0.010034919 0.030435026} 5.5203876 {0 0 0} 0 0 0 3.0 0.0 0.0;;
  slab 100;depth 0;
  set slabRange 0.0;
  set spinX 0; set spinY 30; set spinZ 0; set spinFps 30;  set navX 0; set navY 0; set navZ 0; set navFps 10;
}

function _setSelectionState() {
  select ({0:23});
  set hideNotSelected false;
}

function _setState() {
  initialize;
  set refreshing false;
  _setWindowState;
  _setFileState;
  _setParameterState;
  _setModelState;
  _setPerspectiveState;
  _setSelectionState;
  set refreshing true;
  set antialiasDisplay true;
  set antialiasTranslucent true;
  set antialiasImages true;
}

_setState;

**/
// Jmol perspective:
// screen width height dim: 320 240 320
// perspectiveDepth: true
// cameraDistance(angstroms): 38.642715
// aperatureAngle(degrees): 16.260204
// scalePixelsPerAngstrom: 28.802322
// light source: {-0.34815532, -0.34815532, 0.87038827}
// lighting:   set ambientPercent 45;   set diffusePercent 84;   set specular true;   set specularPercent 22;   set specularPower 40;   set specularExponent 6;   set celShading false;   set celShadingPower 10;   set zShadePower 3;   set zDepth 0;   set zSlab 50;   set zShade false; 
// center: {-0.59871995, 0.010034919, 0.030435026}
// rotationRadius: 5.5203876
// boundboxCenter: {-0.59871995, 0.010034919, 0.030435026}
// translationOffset: 
// zoom: 100.0
// moveto command: moveto 1.0 {0 0 1 0} 100.0 0.0 0.0 {-0.59871995 0.010034919 0.030435026} 5.5203876 {0 0 0} 0 0 0 3.0 0.0 0.0;

// ******************************************************
// Declare the resolution, camera, and light sources.
// ******************************************************

// NOTE: if you plan to render at a different resolution,
// be sure to update the following two lines to maintain
// the correct aspect ratio.

#declare Width = 320;
#declare Height = 240;
#declare minScreenDimension = 240;
#declare showAtoms = true;
#declare showBonds = true;
#declare noShadows = true;
camera{
  perspective
  angle 16.260204
  right < 320, 0, 0>
  up < 0, -240, 0 >
  sky < 0, -1, 0 >
  location < 160.0, 120.0, 0>
  look_at < 160.0, 120.0, 1000 >
}

background { color rgb <0.0,0.0,0.0> }

light_source { <-111.4097,-111.4097, -278.52423>  rgb <0.6,0.6,0.6> }


// ***********************************************
// macros for common shapes
// ***********************************************

#default { finish {
  ambient 0.45
  diffuse 0.84
  specular 0.22
  roughness .00001
  metallic
  phong 0.9
  phong_size 120
}}

#macro check_shadow()
 #if (noShadows)
  no_shadow 
 #end
#end

#declare slabZ = 0;
#declare depthZ = 2147483647;
#declare dzSlab = 10;
#declare dzDepth = dzSlab;
#declare dzStep = 0.001;

#macro clip()
  clipped_by { box {<0,0,slabZ>,<Width,Height,depthZ>} }
#end

#macro circleCap(Z,RADIUS,R,G,B,T)
// cap for lower clip
 #local cutDiff = Z - slabZ;
 #local cutRadius2 = (RADIUS*RADIUS) - (cutDiff*cutDiff);
 #if (cutRadius2 > 0)
  #local cutRadius = sqrt(cutRadius2);
  #if (dzSlab > 0)
   #declare dzSlab = dzSlab - dzStep;
  #end
  cylinder{<X,Y,slabZ-dzSlab>,<X,Y,(slabZ+1)>,cutRadius
   pigment{rgbt<R,G,B,T>}
   translucentFinish(T)
   check_shadow()}
 #end
// cap for upper clip
 #declare cutDiff = Z - depthZ;
 #declare cutRadius2 = (RADIUS*RADIUS) - (cutDiff*cutDiff);
 #if (cutRadius2 > 0)
  #local cutRadius = sqrt(cutRadius2);
  #if (dzDepth > 0)
   #declare dzDepth = dzDepth - dzStep;
  #end
  cylinder{<X,Y,depthZ+dzDepth>,<X,Y,(depthZ-1)>,cutRadius
   pigment{rgbt<R,G,B,T>}
   translucentFinish(T)
   check_shadow()}
 #end
#end

#macro translucentFinish(T)
 #local shineFactor = T;
 #if (T <= 0.25)
  #declare shineFactor = (1.0-4*T);
 #end
 #if (T > 0.25)
  #declare shineFactor = 0;
 #end
 finish {
  ambient 0.45
  diffuse 0.84
  specular 0.22
  roughness .00001
  metallic shineFactor
  phong 0.9*shineFactor
  phong_size 120*shineFactor
}#end

#macro a(X,Y,Z,RADIUS,R,G,B,T)
 sphere{<X,Y,Z>,RADIUS
  pigment{rgbt<R,G,B,T>}
  translucentFinish(T)
  clip()
  check_shadow()}
#end

#macro q(XX,YY,ZZ,XY,XZ,YZ,X,Y,Z,J,R,G,B,T)
 quadric{<XX,YY,ZZ>,<XY,XZ,YZ>,<X,Y,Z>,J
  pigment{rgbt<R,G,B,T>}
  translucentFinish(T)
  clip()
  check_shadow()}
#end

#macro b(X1,Y1,Z1,RADIUS1,X2,Y2,Z2,RADIUS2,R,G,B,T)
 cone{<X1,Y1,Z1>,RADIUS1,<X2,Y2,Z2>,RADIUS2
  pigment{rgbt<R,G,B,T>}
  translucentFinish(T)
  clip()
  check_shadow()}
#end

#macro c(X1,Y1,Z1,RADIUS1,X2,Y2,Z2,RADIUS2,R,G,B,T)
 cone{<X1,Y1,Z1>,RADIUS1,<X2,Y2,Z2>,RADIUS2 open
  pigment{rgbt<R,G,B,T>}
  translucentFinish(T)
  clip()
  check_shadow()}
#end

b(227.0,211.0,1113.0,1.440116,234.0,196.5,1113.0,1.440116,1.0,1.0,1.0,0)
b(234.0,196.5,1113.0,1.440116,241.0,182.0,1113.0,1.440116,0.56640625,0.56640625,0.56640625,0)
a(227.0,211.0,1113.0,1.440116,1.0,1.0,1.0,0)
a(241.0,182.0,1113.0,1.440116,0.56640625,0.56640625,0.56640625,0)
b(208.0,29.0,1139.0,1.440116,213.0,36.0,1126.0,1.440116,1.0,1.0,1.0,0)
b(213.0,36.0,1126.0,1.440116,218.0,43.0,1113.0,1.440116,0.56640625,0.56640625,0.56640625,0)
a(208.0,29.0,1139.0,1.440116,1.0,1.0,1.0,0)
a(218.0,43.0,1113.0,1.440116,0.56640625,0.56640625,0.56640625,0)
b(207.0,28.0,1088.0,1.440116,212.5,35.5,1100.5,1.440116,1.0,1.0,1.0,0)
b(212.5,35.5,1100.5,1.440116,218.0,43.0,1113.0,1.440116,0.56640625,0.56640625,0.56640625,0)
a(207.0,28.0,1088.0,1.440116,1.0,1.0,1.0,0)
a(218.0,43.0,1113.0,1.440116,0.56640625,0.56640625,0.56640625,0)
b(75.0,72.0,1114.0,1.440116,89.5,77.5,1114.0,1.440116,1.0,1.0,1.0,0)
b(89.5,77.5,1114.0,1.440116,104.0,83.0,1114.0,1.440116,0.56640625,0.56640625,0.56640625,0)
a(75.0,72.0,1114.0,1.440116,1.0,1.0,1.0,0)
a(104.0,83.0,1114.0,1.440116,0.56640625,0.56640625,0.56640625,0)
b(54.0,140.0,1113.0,1.440116,68.5,146.0,1112.5,1.440116,1.0,1.0,1.0,0)
b(68.5,146.0,1112.5,1.440116,83.0,152.0,1112.0,1.440116,0.56640625,0.56640625,0.56640625,0)
a(54.0,140.0,1113.0,1.440116,1.0,1.0,1.0,0)
a(83.0,152.0,1112.0,1.440116,0.56640625,0.56640625,0.56640625,0)
b(241.0,182.0,1113.0,1.440116,250.0,181.0,1125.5,1.440116,0.56640625,0.56640625,0.56640625,0)
b(250.0,181.0,1125.5,1.440116,259.0,180.0,1138.0,1.440116,1.0,1.0,1.0,0)
a(241.0,182.0,1113.0,1.440116,0.56640625,0.56640625,0.56640625,0)
a(259.0,180.0,1138.0,1.440116,1.0,1.0,1.0,0)
b(241.0,182.0,1113.0,1.440116,250.0,181.0,1100.0,1.440116,0.56640625,0.56640625,0.56640625,0)
b(250.0,181.0,1100.0,1.440116,259.0,180.0,1087.0,1.440116,1.0,1.0,1.0,0)
a(241.0,182.0,1113.0,1.440116,0.56640625,0.56640625,0.56640625,0)
a(259.0,180.0,1087.0,1.440116,1.0,1.0,1.0,0)
b(218.0,43.0,1113.0,1.440116,233.5,42.5,1112.5,1.440116,0.56640625,0.56640625,0.56640625,0)
b(233.5,42.5,1112.5,1.440116,249.0,42.0,1112.0,1.440116,1.0,1.0,1.0,0)
a(218.0,43.0,1113.0,1.440116,0.56640625,0.56640625,0.56640625,0)
a(249.0,42.0,1112.0,1.440116,1.0,1.0,1.0,0)
b(204.0,83.0,1113.0,1.440116,211.0,63.0,1113.0,1.440116,0.19140625,0.31640625,0.97265625,0)
b(211.0,63.0,1113.0,1.440116,218.0,43.0,1113.0,1.440116,0.56640625,0.56640625,0.56640625,0)
a(204.0,83.0,1113.0,1.440116,0.19140625,0.31640625,0.97265625,0)
a(218.0,43.0,1113.0,1.440116,0.56640625,0.56640625,0.56640625,0)
b(204.0,83.0,1113.0,1.440116,216.5,98.0,1113.0,1.440116,0.19140625,0.31640625,0.97265625,0)
b(216.5,98.0,1113.0,1.440116,229.0,113.0,1113.0,1.440116,0.56640625,0.56640625,0.56640625,0)
a(204.0,83.0,1113.0,1.440116,0.19140625,0.31640625,0.97265625,0)
a(229.0,113.0,1113.0,1.440116,0.56640625,0.56640625,0.56640625,0)
b(229.0,113.0,1113.0,1.440116,247.0,111.0,1113.0,1.440116,0.56640625,0.56640625,0.56640625,0)
b(247.0,111.0,1113.0,1.440116,265.0,109.0,1113.0,1.440116,1.0,0.0546875,0.0546875,0)
a(229.0,113.0,1113.0,1.440116,0.56640625,0.56640625,0.56640625,0)
a(265.0,109.0,1113.0,1.440116,1.0,0.0546875,0.0546875,0)
b(214.0,151.0,1113.0,1.440116,221.5,132.0,1113.0,1.440116,0.19140625,0.31640625,0.97265625,0)
b(221.5,132.0,1113.0,1.440116,229.0,113.0,1113.0,1.440116,0.56640625,0.56640625,0.56640625,0)
a(214.0,151.0,1113.0,1.440116,0.19140625,0.31640625,0.97265625,0)
a(229.0,113.0,1113.0,1.440116,0.56640625,0.56640625,0.56640625,0)
b(214.0,151.0,1113.0,1.440116,227.5,166.5,1113.0,1.440116,0.19140625,0.31640625,0.97265625,0)
b(227.5,166.5,1113.0,1.440116,241.0,182.0,1113.0,1.440116,0.56640625,0.56640625,0.56640625,0)
a(214.0,151.0,1113.0,1.440116,0.19140625,0.31640625,0.97265625,0)
a(241.0,182.0,1113.0,1.440116,0.56640625,0.56640625,0.56640625,0)
b(161.0,192.0,1113.0,1.440116,167.5,176.0,1113.0,1.440116,1.0,0.0546875,0.0546875,0)
b(167.5,176.0,1113.0,1.440116,174.0,160.0,1113.0,1.440116,0.56640625,0.56640625,0.56640625,0)
a(161.0,192.0,1113.0,1.440116,1.0,0.0546875,0.0546875,0)
a(174.0,160.0,1113.0,1.440116,0.56640625,0.56640625,0.56640625,0)
b(174.0,160.0,1113.0,1.440116,194.0,155.5,1113.0,1.440116,0.56640625,0.56640625,0.56640625,0)
b(194.0,155.5,1113.0,1.440116,214.0,151.0,1113.0,1.440116,0.19140625,0.31640625,0.97265625,0)
a(174.0,160.0,1113.0,1.440116,0.56640625,0.56640625,0.56640625,0)
a(214.0,151.0,1113.0,1.440116,0.19140625,0.31640625,0.97265625,0)
b(151.0,126.0,1113.0,1.440116,174.0,160.0,1113.0,1.440116,0.56640625,0.56640625,0.56640625,0)
a(151.0,126.0,1113.0,1.440116,0.56640625,0.56640625,0.56640625,0)
a(174.0,160.0,1113.0,1.440116,0.56640625,0.56640625,0.56640625,0)
b(151.0,126.0,1113.0,1.440116,165.0,90.0,1113.0,1.440116,0.56640625,0.56640625,0.56640625,0)
a(151.0,126.0,1113.0,1.440116,0.56640625,0.56640625,0.56640625,0)
a(165.0,90.0,1113.0,1.440116,0.56640625,0.56640625,0.56640625,0)
b(165.0,90.0,1113.0,1.440116,184.5,86.5,1113.0,1.440116,0.56640625,0.56640625,0.56640625,0)
b(184.5,86.5,1113.0,1.440116,204.0,83.0,1113.0,1.440116,0.19140625,0.31640625,0.97265625,0)
a(165.0,90.0,1113.0,1.440116,0.56640625,0.56640625,0.56640625,0)
a(204.0,83.0,1113.0,1.440116,0.19140625,0.31640625,0.97265625,0)
b(136.0,63.0,1114.0,1.440116,150.5,76.5,1113.5,1.440116,0.19140625,0.31640625,0.97265625,0)
b(150.5,76.5,1113.5,1.440116,165.0,90.0,1113.0,1.440116,0.56640625,0.56640625,0.56640625,0)
a(136.0,63.0,1114.0,1.440116,0.19140625,0.31640625,0.97265625,0)
a(165.0,90.0,1113.0,1.440116,0.56640625,0.56640625,0.56640625,0)
b(104.0,83.0,1114.0,1.440116,120.0,73.0,1114.0,1.440116,0.56640625,0.56640625,0.56640625,0)
b(120.0,73.0,1114.0,1.440116,136.0,63.0,1114.0,1.440116,0.19140625,0.31640625,0.97265625,0)
a(104.0,83.0,1114.0,1.440116,0.56640625,0.56640625,0.56640625,0)
a(136.0,63.0,1114.0,1.440116,0.19140625,0.31640625,0.97265625,0)
b(104.0,83.0,1114.0,1.440116,107.5,102.5,1113.5,1.440116,0.56640625,0.56640625,0.56640625,0)
b(107.5,102.5,1113.5,1.440116,111.0,122.0,1113.0,1.440116,0.19140625,0.31640625,0.97265625,0)
a(104.0,83.0,1114.0,1.440116,0.56640625,0.56640625,0.56640625,0)
a(111.0,122.0,1113.0,1.440116,0.19140625,0.31640625,0.97265625,0)
b(111.0,122.0,1113.0,1.440116,131.0,124.0,1113.0,1.440116,0.19140625,0.31640625,0.97265625,0)
b(131.0,124.0,1113.0,1.440116,151.0,126.0,1113.0,1.440116,0.56640625,0.56640625,0.56640625,0)
a(111.0,122.0,1113.0,1.440116,0.19140625,0.31640625,0.97265625,0)
a(151.0,126.0,1113.0,1.440116,0.56640625,0.56640625,0.56640625,0)
b(83.0,152.0,1112.0,1.440116,85.0,160.5,1099.0,1.440116,0.56640625,0.56640625,0.56640625,0)
b(85.0,160.5,1099.0,1.440116,87.0,169.0,1086.0,1.440116,1.0,1.0,1.0,0)
a(83.0,152.0,1112.0,1.440116,0.56640625,0.56640625,0.56640625,0)
a(87.0,169.0,1086.0,1.440116,1.0,1.0,1.0,0)
b(83.0,152.0,1112.0,1.440116,97.0,137.0,1112.5,1.440116,0.56640625,0.56640625,0.56640625,0)
b(97.0,137.0,1112.5,1.440116,111.0,122.0,1113.0,1.440116,0.19140625,0.31640625,0.97265625,0)
a(83.0,152.0,1112.0,1.440116,0.56640625,0.56640625,0.56640625,0)
a(111.0,122.0,1113.0,1.440116,0.19140625,0.31640625,0.97265625,0)
b(83.0,152.0,1112.0,1.440116,85.5,161.5,1125.0,1.440116,0.56640625,0.56640625,0.56640625,0)
b(85.5,161.5,1125.0,1.440116,88.0,171.0,1138.0,1.440116,1.0,1.0,1.0,0)
a(83.0,152.0,1112.0,1.440116,0.56640625,0.56640625,0.56640625,0)
a(88.0,171.0,1138.0,1.440116,1.0,1.0,1.0,0)
