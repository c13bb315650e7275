/PROG  S45FG
/ATTR
OWNER		= MNEDITOR;
COMMENT		= "vertical_ cart01";
PROG_SIZE	= 0;
CREATE		= DATE 00-01-01  TIME 00:00:00;
MODIFIED	= DATE 00-01-01  TIME 00:00:00;
FILE_NAME	= ;
VERSION		= 0;
LINE_COUNT	= 28;
MEMORY_SIZE	= 0;
PROTECT		= READ_WRITE;
TCD:  STACK_SIZE	= 0,
      TASK_PRIORITY	= 50,
      TIME_SLICE	= 0,
      BUSY_LAMP_OFF	= 0,
      ABORT_REQUEST	= 0,
      PAUSE_REQUEST	= 0;
DEFAULT_GROUP	= 1,*,*,*,*;
CONTROL_CODE	= 00000000 00000000;
/APPL
  ARC : TRUE ;
  ARC Welding Equipment : 1,*,*,*,*;
/MN
   1:  PR[100]=P[10]    ;
   2:  UFRAME[1]=PR[100] ;
   3:  UFRAME_NUM=1 ;
   4:  UTOOL_NUM=1 ;
   5:  CALL HOME(1,20) ;
   6:J P[1] 20% FINE    ;
   7:L P[2] 100mm/sec FINE    ;
   8:L P[3] 50mm/sec FINE    ;
   9:  CALL TOUCH(2,(-1),50.000,10.000,30) ;
  10:L P[6] 30mm/sec FINE INC    ;
  11:  CALL TOUCH(1,1,50.000,10.000,31) ;
  12:L P[7] 30mm/sec FINE INC    ;
  13:  PR[1]=LPOS    ;
  14:L P[4] 50mm/sec FINE    ;
  15:  CALL TOUCH(2,(-1),50.000,10.000,32) ;
  16:L P[8] 30mm/sec FINE INC    ;
  17:  CALL TOUCH(1,1,50.000,10.000,33) ;
  18:L P[9] 30mm/sec FINE INC    ;
  19:  PR[2]=LPOS    ;
  20:L PR[1] 50mm/sec FINE    ;
  21:  Arc Start[12] ;
  22:  Weave Sine[12] ;
  23:L PR[2] WELD_SPEED FINE    ;
  24:  Weave End ;
  25:  Arc End[2] ;
  26:L P[5] 50mm/sec FINE    ;
  27:J P[1] 20% FINE    ;
  28:  CALL HOME(1,20) ;
/POS
P[1:"T00"]{
   GP1:
	UF : 1, UT : 1,
	J1=      0.000 deg,	J2=    -28.840 deg,	J3=     62.090 deg,
	J4=      0.000 deg,	J5=    -96.250 deg,	J6=      0.000 deg
};
P[2:"T01"]{
   GP1:
	UF : 1, UT : 1,
	J1=    -76.489 deg,	J2=      9.014 deg,	J3=     32.090 deg,
	J4=    -94.384 deg,	J5=    -46.921 deg,	J6=    -46.746 deg
};
P[3:"T02"]{
   GP1:
	UF : 1, UT : 1,
	J1=    -15.104 deg,	J2=     12.842 deg,	J3=     12.023 deg,
	J4=    -53.091 deg,	J5=    -74.963 deg,	J6=    -21.876 deg
};
P[4:"T03"]{
   GP1:
	UF : 1, UT : 1,
	J1=    -15.677 deg,	J2=    -17.330 deg,	J3=     40.818 deg,
	J4=    -53.642 deg,	J5=    -73.682 deg,	J6=    -21.088 deg
};
P[5:"T04"]{
   GP1:
	UF : 1, UT : 1,
	J1=    -77.385 deg,	J2=    -18.302 deg,	J3=     57.470 deg,
	J4=    -96.692 deg,	J5=    -46.283 deg,	J6=    -43.968 deg
};
P[6]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =      0.000  mm,	Y =     10.000  mm,	Z =      0.000  mm,
	W =      0.000 deg,	P =      0.000 deg,	R =      0.000 deg
};
P[7]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =    -10.000  mm,	Y =      0.000  mm,	Z =      0.000  mm,
	W =      0.000 deg,	P =      0.000 deg,	R =      0.000 deg
};
P[8]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =      0.000  mm,	Y =     10.000  mm,	Z =      0.000  mm,
	W =      0.000 deg,	P =      0.000 deg,	R =      0.000 deg
};
P[9]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =    -10.000  mm,	Y =      0.000  mm,	Z =      0.000  mm,
	W =      0.000 deg,	P =      0.000 deg,	R =      0.000 deg
};
P[10]{
   GP1:
	UF : 0, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =    809.445  mm,	Y =   -424.673  mm,	Z =   -358.882  mm,
	W =      1.258 deg,	P =      0.271 deg,	R =     90.369 deg
};
/END
