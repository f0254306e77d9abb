// The .btg language. See grammar/README.md for how this file is built and how errors recover.
//
// The parser is written to be LL(1) nearly everywhere (names, calls and keypoint references are
// left-factored), so a syntax error is found at the token that is wrong and the expected set
// ANTLR reports is exact; compiler/parse turns it into a sentence.
//
// compiler/parse never parses a whole file in one go: it cuts the token stream into top-level
// declarations and parses each with `chunk`, so one error costs one declaration.
grammar Btg;

// ---------------------------------------------------------------- parser

chunk : topDecl EOF ;

topDecl
  : domainDecl
  | importDecl
  | typeDecl
  | senseDecl
  | primitiveDecl
  | predicateDecl
  | actionDecl
  | policyDecl
  | sceneDecl
  | taskSetDecl
  ;

// `robot`, `fixture` and `object` introduce scene items but stay usable as names
// (std/manipulation.btg declares `type robot;`).
name : ID | 'robot' | 'fixture' | 'object' ;

domainDecl : 'domain' name ';' ;

importDecl : 'import' STRING ';' ;

// type block, cube : movable keypoints(grasp, top);
typeDecl
  : 'type' names+=name (',' names+=name)* (':' parent=name)?
    ('keypoints' '(' keypoints+=name (',' keypoints+=name)* ')')? ';'
  ;

params : param (',' param)* ;
param  : name ':' type=name ;

// sense resting_on(x: movable, s: surface);
senseDecl : 'sense' name '(' params? ')' ';' ;

// primitive above(p: point, d: length) -> point;
primitiveDecl : 'primitive' name '(' params? ')' ('->' result=name)? ';' ;

// predicate On(x: movable, s: surface) sense resting_on(x, s);
predicateDecl : 'predicate' name '(' params? ')' senseBinding? ';' ;
senseBinding  : 'sense' name '(' (args+=name (',' args+=name)*)? ')' ;

// ---------- action models

actionDecl : 'action' name '(' params? ')' '{' clause* '}' ;

clause
  : kind=('pre' | 'add' | 'del') ':' literalList ';'      # literalClause
  | 'policy' ':' policies+=name ('|' policies+=name)* ';'  # policyClause
  | 'cost' ':' NUMBER ';'                                  # costClause
  ;

// `?` is a hole the compiler fills; an empty list is allowed (`del: ;`).
literalList : hole='?' | (literal (',' literal)*)? ;

literal : negated='not'? predicate=name '(' (term (',' term)*)? ')' ;
term    : name | '_' ;

// ---------- policy templates

policyDecl : 'policy' name '(' params? ')' '{' policyItem* '}' ;
policyItem : hyperParam | call ';' ;

// param approach: length in [4cm, 20cm] = 10cm;   param yaw: angle in {0deg, 90deg};
hyperParam : 'param' name ':' kind=name hyperDomain? ('=' defaultValue=expr)? ';' ;
hyperDomain
  : 'in' ( range='[' lo=expr ',' hi=expr ']' | '{' choices+=expr (',' choices+=expr)* '}' )
  ;

call       : callee=name callArgs ;
callArgs   : '(' (args+=expr (',' args+=expr)*)? ')' ;

expr
  : '-' operand=expr                                   # negateExpr
  | head=name (callArgs | '.' keypoint=name)?          # nameExpr
  | NUMBER                                             # numberExpr
  | QUANTITY                                           # quantityExpr
  | STRING                                             # stringExpr
  | '(' elements+=expr (',' elements+=expr)* ')'       # tupleExpr
  ;

// ---------- scenes

sceneDecl : 'scene' name '{' sceneItem* '}' ;

sceneItem
  : kind=('robot' | 'fixture' | 'object') name ':' type=name '=' shape=call
    ('at' position=expr)? sceneProp* ';'
  ;

sceneProp
  : 'keypoint' name '=' value=expr    # keypointProp
  | key=name value=expr               # valueProp
  ;

// ---------- task sets

taskSetDecl : 'tasks' name ('in' scene=name)? '{' taskSetItem* '}' ;
taskSetItem : objectsClause | initClause | taskDecl ;

objectsClause : 'objects' names+=name (',' names+=name)* ':' type=name ';' ;
initClause    : 'init' ':' (literal (',' literal)*)? ';' ;
taskDecl      : 'task' name ':' 'goal' literal (',' literal)* ';' ;

// ---------------------------------------------------------------- lexer
// compiler/parse feeds the lexer one code unit per source BYTE (bytes >= 0x80 become U+0080 to
// U+00FF), so token indices are byte offsets. Invalid UTF-8 bytes arrive as spaces.
// Keep the keywords first, DOMAIN to GOAL: compiler/parse/syntax_error.cpp relies on the range.

DOMAIN    : 'domain' ;
IMPORT    : 'import' ;
TYPE      : 'type' ;
KEYPOINTS : 'keypoints' ;
SENSE     : 'sense' ;
PRIMITIVE : 'primitive' ;
PREDICATE : 'predicate' ;
ACTION    : 'action' ;
PRE       : 'pre' ;
ADD       : 'add' ;
DEL       : 'del' ;
POLICY    : 'policy' ;
COST      : 'cost' ;
NOT       : 'not' ;
PARAM     : 'param' ;
IN        : 'in' ;
SCENE     : 'scene' ;
ROBOT     : 'robot' ;
FIXTURE   : 'fixture' ;
OBJECT    : 'object' ;
AT        : 'at' ;
KEYPOINT  : 'keypoint' ;
TASKS     : 'tasks' ;
OBJECTS   : 'objects' ;
INIT      : 'init' ;
TASK      : 'task' ;
GOAL      : 'goal' ;

SEMI     : ';' ;
COMMA    : ',' ;
COLON    : ':' ;
LPAREN   : '(' ;
RPAREN   : ')' ;
LBRACE   : '{' ;
RBRACE   : '}' ;
LBRACK   : '[' ;
RBRACK   : ']' ;
ARROW    : '->' ;
QUESTION : '?' ;
PIPE     : '|' ;
EQUALS   : '=' ;
DOT      : '.' ;
MINUS    : '-' ;
WILDCARD : '_' ;   // before ID: a lone `_` is the wildcard, `_x` is a name

ID : [A-Za-z_] [A-Za-z0-9_]* ;

// 4cm, 90deg, 0.1kg, 1e-3m: a number immediately followed by a unit (checked by the checker).
QUANTITY : DIGITS ('.' DIGITS)? EXPONENT? [A-Za-z]+ ;
NUMBER   : DIGITS ('.' DIGITS)? EXPONENT? ;
fragment DIGITS   : [0-9]+ ;
fragment EXPONENT : [eE] [+-]? DIGITS ;

// Escapes are checked by compiler/parse (only \" and \\ mean something).
STRING : '"' ( ~["\\\r\n] | '\\' ~[\r\n] )* '"' ;
// Ends at the line end or EOF; always one character shorter than STRING when that matches.
UNTERMINATED_STRING : '"' ( ~["\\\r\n] | '\\' ~[\r\n] )* '\\'? ;

LINE_COMMENT  : '//' ~[\r\n]* -> channel(HIDDEN) ;
// Written without non-greedy loops so the unterminated form is exactly one character shorter
// than a terminated comment and can only win when there is no closing */.
BLOCK_COMMENT : '/*' ( ~'*' | '*'+ ~[*/] )* '*'+ '/' -> channel(HIDDEN) ;
UNTERMINATED_COMMENT : '/*' ( ~'*' | '*'+ ~[*/] )* '*'* -> channel(HIDDEN) ;

WS : [ \t\r\n\f]+ -> skip ;

// Anything else, one code unit at a time (reported as E010, then dropped).
ERROR_CHAR : . ;
