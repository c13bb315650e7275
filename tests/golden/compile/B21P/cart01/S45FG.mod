MODULE S45FG
  ! vertical_fillet_std on cart01, section S45FG of block B21P: written by weldc compile
  LOCAL CONST jointtarget jT00 := [[0.0000,-28.8400,62.0900,0.0000,-96.2500,0.0000],[9E9,9E9,9E9,9E9,9E9,9E9]];
  LOCAL CONST jointtarget jT01 := [[-76.4892,9.0137,32.0903,-94.3840,-46.9207,-46.7461],[9E9,9E9,9E9,9E9,9E9,9E9]];
  LOCAL CONST jointtarget jT02 := [[-15.1046,12.8428,12.0221,-53.0920,-74.9631,-21.8764],[9E9,9E9,9E9,9E9,9E9,9E9]];
  LOCAL CONST jointtarget jT03 := [[-15.6772,-17.3297,40.8177,-53.6425,-73.6818,-21.0882],[9E9,9E9,9E9,9E9,9E9,9E9]];
  LOCAL CONST jointtarget jT04 := [[-77.3846,-18.3022,57.4700,-96.6919,-46.2831,-43.9673],[9E9,9E9,9E9,9E9,9E9,9E9]];
  LOCAL VAR robtarget pP01;
  LOCAL VAR robtarget pP02;
  LOCAL VAR robtarget pP30;
  LOCAL VAR robtarget pP31;
  LOCAL VAR robtarget pP32;
  LOCAL VAR robtarget pP33;
  LOCAL PERS wobjdata wSection := [FALSE,TRUE,"",[[809.445,-424.673,-358.882],[0.704800646,0.006059141,0.009452234,0.709316567]],[[0,0,0],[1,0,0,0]]];
  LOCAL CONST speeddata vw3 := [30.0,500,5000,1000];
  LOCAL CONST speeddata vw2 := [50.0,500,5000,1000];
  LOCAL CONST speeddata vw1 := [100.0,500,5000,1000];

  PROC weld_S45FG()
    WHome 1;
    VelSet 20,5000;
    MoveAbsJ jT00,vmax,fine,tWeld;
    VelSet 100,5000;
    MoveL CalcRobT(jT01,tWeld\WObj:=wSection),vw1,fine,tWeld\WObj:=wSection;
    MoveL CalcRobT(jT02,tWeld\WObj:=wSection),vw2,fine,tWeld\WObj:=wSection;
    WTouch 2,-1,50.0,10.0,pP30,wSection;
    MoveL Offs(CRobT(\Tool:=tWeld\WObj:=wSection),0.000,10.000,0.000),vw3,fine,tWeld\WObj:=wSection;
    WTouch 1,1,50.0,10.0,pP31,wSection;
    MoveL Offs(CRobT(\Tool:=tWeld\WObj:=wSection),-10.000,0.000,0.000),vw3,fine,tWeld\WObj:=wSection;
    pP01 := CRobT(\Tool:=tWeld\WObj:=wSection);
    MoveL CalcRobT(jT03,tWeld\WObj:=wSection),vw2,fine,tWeld\WObj:=wSection;
    WTouch 2,-1,50.0,10.0,pP32,wSection;
    MoveL Offs(CRobT(\Tool:=tWeld\WObj:=wSection),0.000,10.000,0.000),vw3,fine,tWeld\WObj:=wSection;
    WTouch 1,1,50.0,10.0,pP33,wSection;
    MoveL Offs(CRobT(\Tool:=tWeld\WObj:=wSection),-10.000,0.000,0.000),vw3,fine,tWeld\WObj:=wSection;
    pP02 := CRobT(\Tool:=tWeld\WObj:=wSection);
    MoveL pP01,vw2,fine,tWeld\WObj:=wSection;
    ArcLStart CRobT(\Tool:=tWeld\WObj:=wSection),v10,seam12,weld12,fine,tWeld\WObj:=wSection;
    ArcLEnd pP02,v10,seam12,weld12\Weave:=weave12,fine,tWeld\WObj:=wSection;
    MoveL CalcRobT(jT04,tWeld\WObj:=wSection),vw2,fine,tWeld\WObj:=wSection;
    VelSet 20,5000;
    MoveAbsJ jT00,vmax,fine,tWeld;
    VelSet 100,5000;
    WHome 1;
  ENDPROC
ENDMODULE
