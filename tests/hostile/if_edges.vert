// expect ok
// Conditionals at their edges: short circuits past undefined names, nesting,
// skipped text full of what would be errors, and octal and hex numbers.
#if 1 || UNDEFINED
#  if 0 && (1 / 0)
#    error not reached
#  elif (010 == 8) && (0x10 == 16) && (-2147483647 - 1 < 0) && (~0 == -1)
#    define OK 1
#  else
#    error not reached
#  endif
#else
   this text is skipped $ @ ` with characters GLSL does not have
#  unknown_directive
#endif
#if !defined(OK) || !defined OK
#error OK is not defined
#endif
void main() { gl_Position = vec4(float(OK)); }
