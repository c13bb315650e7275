/PROG  S45FL1
/ATTR
OWNER		= MNEDITOR;
COMMENT		= "combined_ cart01";
PROG_SIZE	= 0;
CREATE		= DATE 00-01-01  TIME 00:00:00;
MODIFIED	= DATE 00-01-01  TIME 00:00:00;
FILE_NAME	= ;
VERSION		= 0;
LINE_COUNT	= 91;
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
   1:  PR[100]=P[34]    ;
   2:  UFRAME[1]=PR[100] ;
   3:  UFRAME_NUM=1 ;
   4:  UTOOL_NUM=1 ;
   5:  CALL HOME(1,20) ;
   6:J P[1] 20% FINE    ;
   7:L P[2] 50mm/sec FINE    ;
   8:L P[3] 50mm/sec FINE    ;
   9:  CALL TOUCH(3,(-1),50.000,10.000,30) ;
  10:L P[13] 30mm/sec FINE INC    ;
  11:  CALL TOUCH(2,(-1),50.000,10.000,31) ;
  12:L P[14] 30mm/sec FINE INC    ;
  13:  PR[1]=LPOS    ;
  14:L P[4] 50mm/sec FINE    ;
  15:  CALL TOUCH(3,(-1),50.000,10.000,32) ;
  16:L P[15] 30mm/sec FINE INC    ;
  17:  CALL TOUCH(2,(-1),50.000,10.000,33) ;
  18:L P[16] 30mm/sec FINE INC    ;
  19:  PR[2]=LPOS    ;
  20:L PR[1] 50mm/sec FINE    ;
  21:  Arc Start[22] ;
  22:L PR[2] 32cm/min FINE    ;
  23:  Arc End[2] ;
  24:L P[5] 50mm/sec FINE    ;
  25:  CALL TOUCH(2,(-1),50.000,10.000,34) ;
  26:L P[17] 30mm/sec FINE INC    ;
  27:  CALL TOUCH(1,1,50.000,10.000,35) ;
  28:L P[18] 30mm/sec FINE INC    ;
  29:  PR[3]=LPOS    ;
  30:L P[6] 50mm/sec FINE    ;
  31:  CALL TOUCH(2,(-1),50.000,10.000,36) ;
  32:L P[19] 30mm/sec FINE INC    ;
  33:  CALL TOUCH(1,1,50.000,10.000,37) ;
  34:L P[20] 30mm/sec FINE INC    ;
  35:  PR[4]=LPOS    ;
  36:L P[21] 30mm/sec FINE INC    ;
  37:L P[22] 30mm/sec FINE INC    ;
  38:L P[23] 30mm/sec FINE INC    ;
  39:  CALL TOUCH(3,(-1),50.000,10.000,38) ;
  40:L P[24] 30mm/sec FINE INC    ;
  41:  PR[5]=LPOS    ;
  42:L P[7] 60cm/min FINE    ;
  43:L P[8] 20mm/sec FINE    ;
  44:  CALL TOUCH(2,(-1),50.000,10.000,39) ;
  45:L P[25] 30mm/sec FINE INC    ;
  46:  CALL TOUCH(1,(-1),50.000,10.000,40) ;
  47:L P[26] 30mm/sec FINE INC    ;
  48:  PR[6]=LPOS    ;
  49:L P[9] 25mm/sec FINE    ;
  50:  CALL TOUCH(2,(-1),50.000,10.000,41) ;
  51:L P[27] 30mm/sec FINE INC    ;
  52:  CALL TOUCH(1,(-1),50.000,10.000,42) ;
  53:L P[28] 30mm/sec FINE INC    ;
  54:  PR[7]=LPOS    ;
  55:L P[8] 50mm/sec FINE    ;
  56:L P[7] 20mm/sec FINE    ;
  57:L P[6] 20mm/sec FINE    ;
  58:L PR[3] 50mm/sec FINE    ;
  59:  Arc Start[12] ;
  60:  Weave Sine[12] ;
  61:L PR[4] WELD_SPEED FINE    ;
  62:  Weave End ;
  63:  Arc End[1] ;
  64:  Arc Start[11] ;
  65:C PR[5]    
    :  PR[6] 20cm/min FINE    ;
  66:  Arc End[1] ;
  67:  Arc Start[12] ;
  68:  Weave Sine[12] ;
  69:L PR[7] WELD_SPEED FINE    ;
  70:  Weave End ;
  71:  Arc End[2] ;
  72:L P[10] 50mm/sec FINE    ;
  73:  CALL TOUCH(3,(-1),50.000,10.000,43) ;
  74:L P[29] 30mm/sec FINE INC    ;
  75:  CALL TOUCH(2,(-1),50.000,10.000,44) ;
  76:L P[30] 30mm/sec FINE INC    ;
  77:  PR[8]=LPOS    ;
  78:L P[11] 50mm/sec FINE    ;
  79:  CALL TOUCH(3,(-1),50.000,10.000,45) ;
  80:L P[31] 30mm/sec FINE INC    ;
  81:  CALL TOUCH(2,(-1),50.000,10.000,46) ;
  82:L P[32] 30mm/sec FINE INC    ;
  83:  PR[9]=LPOS    ;
  84:L PR[8] 50mm/sec FINE    ;
  85:  Arc Start[22] ;
  86:L PR[9] 32cm/min FINE    ;
  87:  Arc End[2] ;
  88:L P[12] 50mm/sec FINE    ;
  89:L P[33] 50mm/sec FINE INC    ;
  90:J P[1] 20% FINE    ;
  91:  CALL HOME(1,20) ;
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
	J1=    -88.241 deg,	J2=      4.226 deg,	J3=     25.816 deg,
	J4=    -74.194 deg,	J5=    -65.324 deg,	J6=    -33.465 deg
};
P[3:"T02"]{
   GP1:
	UF : 1, UT : 1,
	J1=    -65.360 deg,	J2=     16.222 deg,	J3=      5.117 deg,
	J4=    -57.915 deg,	J5=    -71.268 deg,	J6=    -20.982 deg
};
P[4:"T03"]{
   GP1:
	UF : 1, UT : 1,
	J1=    -64.693 deg,	J2=     15.400 deg,	J3=      2.761 deg,
	J4=    -86.029 deg,	J5=    -60.678 deg,	J6=    -19.958 deg
};
P[5:"T04"]{
   GP1:
	UF : 1, UT : 1,
	J1=    -66.738 deg,	J2=     10.776 deg,	J3=     -4.562 deg,
	J4=   -110.007 deg,	J5=    -58.787 deg,	J6=     -5.139 deg
};
P[6:"T05"]{
   GP1:
	UF : 1, UT : 1,
	J1=    -66.833 deg,	J2=    -14.971 deg,	J3=     20.353 deg,
	J4=   -110.581 deg,	J5=    -58.767 deg,	J6=     -4.092 deg
};
P[7:"T06"]{
   GP1:
	UF : 1, UT : 1,
	J1=     -2.398 deg,	J2=    -10.300 deg,	J3=     45.351 deg,
	J4=     -2.878 deg,	J5=    -96.977 deg,	J6=     -2.952 deg
};
P[8:"T07"]{
   GP1:
	UF : 1, UT : 1,
	J1=     37.421 deg,	J2=    -14.477 deg,	J3=     -7.223 deg,
	J4=     93.720 deg,	J5=    -62.740 deg,	J6=    -24.931 deg
};
P[9:"T08"]{
   GP1:
	UF : 1, UT : 1,
	J1=     38.070 deg,	J2=     11.268 deg,	J3=    -32.134 deg,
	J4=     93.991 deg,	J5=    -62.610 deg,	J6=    -23.996 deg
};
P[10:"T09"]{
   GP1:
	UF : 1, UT : 1,
	J1=     39.648 deg,	J2=     15.734 deg,	J3=    -24.511 deg,
	J4=     73.918 deg,	J5=    -60.177 deg,	J6=     -9.961 deg
};
P[11:"T10"]{
   GP1:
	UF : 1, UT : 1,
	J1=     50.782 deg,	J2=     16.653 deg,	J3=    -17.281 deg,
	J4=     50.429 deg,	J5=    -62.184 deg,	J6=     -0.679 deg
};
P[12:"T11"]{
   GP1:
	UF : 1, UT : 1,
	J1=     63.320 deg,	J2=      4.299 deg,	J3=      0.381 deg,
	J4=     60.488 deg,	J5=    -65.029 deg,	J6=      4.553 deg
};
P[13]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =      0.000  mm,	Y =      0.000  mm,	Z =     10.000  mm,
	W =      0.000 deg,	P =      0.000 deg,	R =      0.000 deg
};
P[14]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =      0.000  mm,	Y =     10.000  mm,	Z =      0.000  mm,
	W =      0.000 deg,	P =      0.000 deg,	R =      0.000 deg
};
P[15]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =      0.000  mm,	Y =      0.000  mm,	Z =     10.000  mm,
	W =      0.000 deg,	P =      0.000 deg,	R =      0.000 deg
};
P[16]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =      0.000  mm,	Y =     10.000  mm,	Z =      0.000  mm,
	W =      0.000 deg,	P =      0.000 deg,	R =      0.000 deg
};
P[17]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =      0.000  mm,	Y =     10.000  mm,	Z =      0.000  mm,
	W =      0.000 deg,	P =      0.000 deg,	R =      0.000 deg
};
P[18]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =     -3.000  mm,	Y =     -7.000  mm,	Z =      0.000  mm,
	W =      0.000 deg,	P =      0.000 deg,	R =      0.000 deg
};
P[19]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =      0.000  mm,	Y =     10.000  mm,	Z =      0.000  mm,
	W =      0.000 deg,	P =      0.000 deg,	R =      0.000 deg
};
P[20]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =     -3.000  mm,	Y =     -7.000  mm,	Z =      0.000  mm,
	W =      0.000 deg,	P =      0.000 deg,	R =      0.000 deg
};
P[21]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =    -10.000  mm,	Y =      0.000  mm,	Z =      0.000  mm,
	W =      0.000 deg,	P =      0.000 deg,	R =      0.000 deg
};
P[22]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =      0.000  mm,	Y =      0.000  mm,	Z =     40.000  mm,
	W =      0.000 deg,	P =      0.000 deg,	R =      0.000 deg
};
P[23]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =     16.000  mm,	Y =      0.000  mm,	Z =      0.000  mm,
	W =      0.000 deg,	P =      0.000 deg,	R =      0.000 deg
};
P[24]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =      0.000  mm,	Y =      0.000  mm,	Z =     10.000  mm,
	W =      0.000 deg,	P =      0.000 deg,	R =      0.000 deg
};
P[25]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =      0.000  mm,	Y =     10.000  mm,	Z =      0.000  mm,
	W =      0.000 deg,	P =      0.000 deg,	R =      0.000 deg
};
P[26]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =      3.000  mm,	Y =     -7.000  mm,	Z =      0.000  mm,
	W =      0.000 deg,	P =      0.000 deg,	R =      0.000 deg
};
P[27]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =      0.000  mm,	Y =     10.000  mm,	Z =      0.000  mm,
	W =      0.000 deg,	P =      0.000 deg,	R =      0.000 deg
};
P[28]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =      3.000  mm,	Y =     -7.000  mm,	Z =      0.000  mm,
	W =      0.000 deg,	P =      0.000 deg,	R =      0.000 deg
};
P[29]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =      0.000  mm,	Y =      0.000  mm,	Z =     10.000  mm,
	W =      0.000 deg,	P =      0.000 deg,	R =      0.000 deg
};
P[30]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =      0.000  mm,	Y =     10.000  mm,	Z =      0.000  mm,
	W =      0.000 deg,	P =      0.000 deg,	R =      0.000 deg
};
P[31]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =      0.000  mm,	Y =      0.000  mm,	Z =     10.000  mm,
	W =      0.000 deg,	P =      0.000 deg,	R =      0.000 deg
};
P[32]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =      0.000  mm,	Y =     10.000  mm,	Z =      0.000  mm,
	W =      0.000 deg,	P =      0.000 deg,	R =      0.000 deg
};
P[33]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =      0.000  mm,	Y =     80.000  mm,	Z =     80.000  mm,
	W =      0.000 deg,	P =      0.000 deg,	R =      0.000 deg
};
P[34]{
   GP1:
	UF : 0, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =    809.445  mm,	Y =   -424.673  mm,	Z =   -358.882  mm,
	W =      1.258 deg,	P =      0.271 deg,	R =     90.369 deg
};
/END
