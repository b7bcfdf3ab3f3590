// The condition of #if is macro-expanded before it is evaluated.
#define C0 1
#define C1 C0 + C0
#define C2 C1 + C1
#define C3 C2 + C2
#define C4 C3 + C3
#define C5 C4 + C4
#define C6 C5 + C5
#define C7 C6 + C6
#define C8 C7 + C7
#define C9 C8 + C8
#define C10 C9 + C9
#define C11 C10 + C10
#define C12 C11 + C11
#define C13 C12 + C12
#define C14 C13 + C13
#define C15 C14 + C14
#define C16 C15 + C15
#define C17 C16 + C16
#define C18 C17 + C17
#define C19 C18 + C18
#define C20 C19 + C19
#define C21 C20 + C20
#define C22 C21 + C21
#define C23 C22 + C22
#define C24 C23 + C23
#define C25 C24 + C24
#define C26 C25 + C25
#define C27 C26 + C26
#define C28 C27 + C27
#define C29 C28 + C28
#define C30 C29 + C29
#define C31 C30 + C30
#define C32 C31 + C31
#define C33 C32 + C32
#define C34 C33 + C33
#define C35 C34 + C34
#define C36 C35 + C35
#define C37 C36 + C36
#define C38 C37 + C37
#define C39 C38 + C38
#define C40 C39 + C39
#if C40
#endif
precision mediump float;
void main() { gl_FragColor = vec4(1.0); }
