/PROG  S45FL1
/ATTR
OWNER		= MNEDITOR;
COMMENT		= "combined_std cart01";
PROG_SIZE	= 0;
CREATE		= DATE 00-01-01  TIME 00:00:00;
MODIFIED	= DATE 00-01-01  TIME 00:00:00;
FILE_NAME	= ;
VERSION		= 0;
LINE_COUNT	= 70;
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
/MN
   1:  UFRAME_NUM=0 ;
   2:  UTOOL_NUM=1 ;
   3:  CALL HOME(1,20) ;
   4:J P[1] 20% FINE ;
   5:L P[2] 100mm/sec FINE ;
   6:L P[3] 50mm/sec FINE ;
   7:  CALL TOUCH(3,-1,50.000,10.000,30) ;
   8:L P[13] 30mm/sec FINE INC ;
   9:  CALL TOUCH(2,-1,50.000,10.000,31) ;
  10:L P[14] 30mm/sec FINE INC ;
  11:  PR[1]=LPOS ;
  12:L P[4] 50mm/sec FINE ;
  13:  CALL TOUCH(3,-1,50.000,10.000,32) ;
  14:L P[15] 30mm/sec FINE INC ;
  15:  CALL TOUCH(2,-1,50.000,10.000,33) ;
  16:L P[16] 30mm/sec FINE INC ;
  17:  PR[2]=LPOS ;
  18:L PR[1] 50mm/sec FINE ;
  19:  Arc Start[22] ;
  20:L PR[2] 32cm/min FINE ;
  21:  Arc End[2] ;
  22:L P[5] 50mm/sec FINE ;
  23:  CALL TOUCH(2,-1,50.000,10.000,34) ;
  24:L P[17] 30mm/sec FINE INC ;
  25:  CALL TOUCH(1,1,50.000,10.000,35) ;
  26:L P[18] 30mm/sec FINE INC ;
  27:  PR[3]=LPOS ;
  28:L P[7] 50mm/sec FINE ;
  29:  CALL TOUCH(3,-1,50.000,10.000,36) ;
  30:L P[19] 30mm/sec FINE INC ;
  31:  PR[4]=LPOS ;
  32:L P[9] 50mm/sec FINE ;
  33:  CALL TOUCH(2,-1,50.000,10.000,37) ;
  34:L P[20] 30mm/sec FINE INC ;
  35:  CALL TOUCH(1,-1,50.000,10.000,38) ;
  36:L P[21] 30mm/sec FINE INC ;
  37:  PR[5]=LPOS ;
  38:L PR[3] 50mm/sec FINE ;
  39:  Arc Start[12] ;
  40:  Weave Sine[12] ;
  41:L P[6] WELD_SPEED FINE ;
  42:  Weave End ;
  43:  Arc End[1] ;
  44:  Arc Start[11] ;
  45:C PR[4]
    :  P[8] 20cm/min FINE ;
  46:  Arc End[1] ;
  47:  Arc Start[12] ;
  48:  Weave Sine[12] ;
  49:L PR[5] WELD_SPEED FINE ;
  50:  Weave End ;
  51:  Arc End[2] ;
  52:L P[10] 50mm/sec FINE ;
  53:  CALL TOUCH(3,-1,50.000,10.000,39) ;
  54:L P[22] 30mm/sec FINE INC ;
  55:  CALL TOUCH(2,-1,50.000,10.000,40) ;
  56:L P[23] 30mm/sec FINE INC ;
  57:  PR[6]=LPOS ;
  58:L P[11] 50mm/sec FINE ;
  59:  CALL TOUCH(3,-1,50.000,10.000,41) ;
  60:L P[24] 30mm/sec FINE INC ;
  61:  CALL TOUCH(2,-1,50.000,10.000,42) ;
  62:L P[25] 30mm/sec FINE INC ;
  63:  PR[7]=LPOS ;
  64:L PR[6] 50mm/sec FINE ;
  65:  Arc Start[22] ;
  66:L PR[7] 32cm/min FINE ;
  67:  Arc End[2] ;
  68:L P[12] 50mm/sec FINE ;
  69:J P[1] 20% FINE ;
  70:  CALL HOME(1,20) ;
/POS
P[1:"T00"]{
   GP1:
	UF : 0, UT : 1,
	J1=      0.000 deg,	J2=    -28.840 deg,	J3=     62.090 deg,
	J4=      0.000 deg,	J5=    -96.250 deg,	J6=      0.000 deg
};
P[2:"T01"]{
   GP1:
	UF : 0, UT : 1,
	J1=    -87.854 deg,	J2=      2.195 deg,	J3=     29.543 deg,
	J4=    -73.169 deg,	J5=    -65.967 deg,	J6=    -35.208 deg
};
P[3:"T02"]{
   GP1:
	UF : 0, UT : 1,
	J1=    -64.081 deg,	J2=     13.944 deg,	J3=      9.138 deg,
	J4=    -56.359 deg,	J5=    -72.603 deg,	J6=    -22.282 deg
};
P[4:"T03"]{
   GP1:
	UF : 0, UT : 1,
	J1=    -21.427 deg,	J2=     20.672 deg,	J3=     12.024 deg,
	J4=    -19.622 deg,	J5=    -92.370 deg,	J6=    -12.549 deg
};
P[5:"T04"]{
   GP1:
	UF : 0, UT : 1,
	J1=    -64.151 deg,	J2=      8.071 deg,	J3=     -1.196 deg,
	J4=   -107.004 deg,	J5=    -58.824 deg,	J6=     -6.006 deg
};
P[6:"T05"]{
   GP1:
	UF : 0, UT : 1,
	J1=    -60.109 deg,	J2=    -19.726 deg,	J3=     23.995 deg,
	J4=   -104.273 deg,	J5=    -59.566 deg,	J6=     -3.198 deg
};
P[7:"T06"]{
   GP1:
	UF : 0, UT : 1,
	J1=     -2.262 deg,	J2=    -15.048 deg,	J3=     46.859 deg,
	J4=     -2.645 deg,	J5=    -93.749 deg,	J6=     -2.742 deg
};
P[8:"T07"]{
   GP1:
	UF : 0, UT : 1,
	J1=     32.591 deg,	J2=    -19.131 deg,	J3=     -3.880 deg,
	J4=     90.040 deg,	J5=    -61.021 deg,	J6=    -26.577 deg
};
P[9:"T08"]{
   GP1:
	UF : 0, UT : 1,
	J1=     36.336 deg,	J2=      8.563 deg,	J3=    -28.910 deg,
	J4=     92.078 deg,	J5=    -62.013 deg,	J6=    -23.468 deg
};
P[10:"T09"]{
   GP1:
	UF : 0, UT : 1,
	J1=     16.955 deg,	J2=     20.715 deg,	J3=      4.125 deg,
	J4=     14.206 deg,	J5=    -86.243 deg,	J6=      6.141 deg
};
P[11:"T10"]{
   GP1:
	UF : 0, UT : 1,
	J1=     49.709 deg,	J2=     14.332 deg,	J3=    -12.724 deg,
	J4=     48.456 deg,	J5=    -63.664 deg,	J6=      1.176 deg
};
P[12:"T11"]{
   GP1:
	UF : 0, UT : 1,
	J1=     62.508 deg,	J2=      2.198 deg,	J3=      4.363 deg,
	J4=     58.933 deg,	J5=    -66.070 deg,	J6=      6.256 deg
};
P[13]{
   GP1:
	UF : 0, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =      0.000  mm,	Y =      0.000  mm,	Z =     10.000  mm,
	W =      0.000 deg,	P =      0.000 deg,	R =      0.000 deg
};
P[14]{
   GP1:
	UF : 0, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =      0.000  mm,	Y =     10.000  mm,	Z =      0.000  mm,
	W =      0.000 deg,	P =      0.000 deg,	R =      0.000 deg
};
P[15]{
   GP1:
	UF : 0, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =      0.000  mm,	Y =      0.000  mm,	Z =     10.000  mm,
	W =      0.000 deg,	P =      0.000 deg,	R =      0.000 deg
};
P[16]{
   GP1:
	UF : 0, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =      0.000  mm,	Y =     10.000  mm,	Z =      0.000  mm,
	W =      0.000 deg,	P =      0.000 deg,	R =      0.000 deg
};
P[17]{
   GP1:
	UF : 0, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =      0.000  mm,	Y =     10.000  mm,	Z =      0.000  mm,
	W =      0.000 deg,	P =      0.000 deg,	R =      0.000 deg
};
P[18]{
   GP1:
	UF : 0, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =    -10.000  mm,	Y =      0.000  mm,	Z =      0.000  mm,
	W =      0.000 deg,	P =      0.000 deg,	R =      0.000 deg
};
P[19]{
   GP1:
	UF : 0, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =      0.000  mm,	Y =      0.000  mm,	Z =     10.000  mm,
	W =      0.000 deg,	P =      0.000 deg,	R =      0.000 deg
};
P[20]{
   GP1:
	UF : 0, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =      0.000  mm,	Y =     10.000  mm,	Z =      0.000  mm,
	W =      0.000 deg,	P =      0.000 deg,	R =      0.000 deg
};
P[21]{
   GP1:
	UF : 0, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =     10.000  mm,	Y =      0.000  mm,	Z =      0.000  mm,
	W =      0.000 deg,	P =      0.000 deg,	R =      0.000 deg
};
P[22]{
   GP1:
	UF : 0, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =      0.000  mm,	Y =      0.000  mm,	Z =     10.000  mm,
	W =      0.000 deg,	P =      0.000 deg,	R =      0.000 deg
};
P[23]{
   GP1:
	UF : 0, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =      0.000  mm,	Y =     10.000  mm,	Z =      0.000  mm,
	W =      0.000 deg,	P =      0.000 deg,	R =      0.000 deg
};
P[24]{
   GP1:
	UF : 0, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =      0.000  mm,	Y =      0.000  mm,	Z =     10.000  mm,
	W =      0.000 deg,	P =      0.000 deg,	R =      0.000 deg
};
P[25]{
   GP1:
	UF : 0, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =      0.000  mm,	Y =     10.000  mm,	Z =      0.000  mm,
	W =      0.000 deg,	P =      0.000 deg,	R =      0.000 deg
};
/END
