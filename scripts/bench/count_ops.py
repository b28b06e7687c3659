#!/usr/bin/python3
"""Count the arithmetic operations of C functions, one rule for both sides.

    scripts/bench/count_ops.py FILE.c FUNCTION...

Prints "FUNCTION OPS" a line. The rule, applied to the function's body:
  - each + - * / (binary or unary, and += -= *= /=) is one operation;
  - each call of a library function (sin, cos, sqrt, pow, ...) is one;
  - a call of a function defined in the same file counts that function's
    operations instead, so splitting code into helpers hides nothing;
  - not counted: a sign on a numeric literal (-2) or a literal macro
    (NAME_LIT(2.0)), an operation between two
    literals in parentheses ((1.0/2.0), folded at compile time), pointer
    declarations and dereferences, casts, and array indexing.
The count is static: a body with a loop is refused rather than miscounted.
"""
import re
import sys

TOKEN = re.compile(r'''
    (?P<num>(\d+\.\d*|\.\d+|\d+)([eE][+-]?\d+)?[fFlLuU]*)
  | (?P<id>[A-Za-z_]\w*)
  | (?P<op>->|\+\+|--|[-+*/%&|^<>=!]=|&&|\|\||<<|>>|[-+*/%=<>!&|^~?:;,.(){}\[\]])
''', re.X)
KEYWORDS = {'if', 'else', 'while', 'for', 'do', 'switch', 'return', 'sizeof', 'case', 'default'}
LOOPS = {'for', 'while', 'do'}
TYPES = {'double', 'float', 'int', 'long', 'char', 'void', 'const', 'unsigned', 'static', 'struct'}
ARITH = {'+', '-', '*', '/', '+=', '-=', '*=', '/='}
# After these a + - * is unary (or a dereference), not binary.
OPERAND_BEFORE = {'num', 'id', ')', ']'}


def tokens(src):
    src = re.sub(r'/\*.*?\*/', ' ', src, flags=re.S)
    src = re.sub(r'//[^\n]*', ' ', src)
    src = re.sub(r'^\s*#[^\n]*', ' ', src, flags=re.M)
    out = []
    for m in TOKEN.finditer(src):
        kind = m.lastgroup
        text = m.group(kind)
        out.append((kind if kind != 'op' else text, text))
    # NAME_LIT(1.0), a literal in the scalar type's precision, is a literal.
    i = 0
    while i + 3 < len(out):
        if (out[i][0] == 'id' and out[i][1].endswith('_LIT') and out[i + 1][0] == '('
                and out[i + 2][0] == 'num' and out[i + 3][0] == ')'):
            out[i:i + 4] = [out[i + 2]]
        i += 1
    return out


def bodies(toks):
    """name -> token list of the body of each function defined in the file."""
    found = {}
    i = 0
    while i < len(toks):
        if toks[i][0] == 'id' and i + 1 < len(toks) and toks[i + 1][0] == '(':
            j, depth = i + 1, 0
            while j < len(toks):  # skip the parameter list
                depth += toks[j][0] == '('
                depth -= toks[j][0] == ')'
                j += 1
                if depth == 0:
                    break
            if j < len(toks) and toks[j][0] == '{' and toks[i][1] not in KEYWORDS:
                k, depth = j, 0
                while k < len(toks):
                    depth += toks[k][0] == '{'
                    depth -= toks[k][0] == '}'
                    k += 1
                    if depth == 0:
                        break
                found[toks[i][1]] = toks[j + 1:k - 1]
                i = k
                continue
        i += 1
    return found


def count(name, defs, memo, path):
    if name in memo:
        return memo[name]
    body = defs[name]
    ops = 0
    for i, (kind, text) in enumerate(body):
        prev = body[i - 1] if i else ('{', '{')
        nxt = body[i + 1] if i + 1 < len(body) else (';', ';')
        if kind == 'id' and text in LOOPS:
            sys.exit('count_ops.py: %s: %s has a loop; a static count would be wrong' % (path, name))
        if kind == 'id' and nxt[0] == '(' and text not in KEYWORDS and text not in TYPES:
            ops += count(text, defs, memo, path) if text in defs else 1
        elif kind in ARITH:
            unary = prev[0] not in OPERAND_BEFORE
            if unary and (kind == '*' or nxt[0] == 'num'):
                continue  # dereference, or the sign of a literal
            if kind == '*' and prev[0] == 'id' and (prev[1] in TYPES or prev[1].endswith(('_real', '_params'))):
                continue  # pointer declaration
            if (not unary and prev[0] == 'num' and nxt[0] == 'num'
                    and i >= 2 and body[i - 2][0] == '(' and i + 2 < len(body) and body[i + 2][0] == ')'):
                continue  # (literal op literal): folded
            ops += 1
    memo[name] = ops
    return ops


def main():
    if len(sys.argv) < 3:
        sys.exit('usage: count_ops.py FILE.c FUNCTION...')
    path = sys.argv[1]
    try:
        with open(path) as f:
            defs = bodies(tokens(f.read()))
    except OSError as e:
        sys.exit('count_ops.py: %s: %s' % (path, e.strerror))
    memo = {}
    for name in sys.argv[2:]:
        if name not in defs:
            sys.exit('count_ops.py: %s: no definition of %s' % (path, name))
        print(name, count(name, defs, memo, path))


if __name__ == '__main__':
    main()
