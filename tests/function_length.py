#!/usr/bin/env python3
"""No function longer than LIMIT lines (its body, from the opening brace to the closing one).

    function_length.py LIMIT DIR...

Exit 1 naming every longer function, 0 when there is none. A function is a brace opened outside
any other function body whose code before it ends in ')' or in const/override/noexcept/final
(constructors with initialiser lists too); strings, characters and comments are skipped.
"""
import pathlib
import re
import sys


def code_only(text):
    """the text with comments, strings and character literals blanked (newlines kept)"""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith('//', i):
            j = text.find('\n', i)
            j = n if j < 0 else j
            out.append(' ' * (j - i))
            i = j
        elif text.startswith('/*', i):
            j = text.find('*/', i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r'[^\n]', ' ', text[i:j]))
            i = j
        elif c == 'R' and text.startswith('R"', i):
            m = re.match(r'R"([^(]*)\(', text[i:])
            end = text.find(')' + m.group(1) + '"', i) if m else -1
            j = n if end < 0 else end + len(m.group(1)) + 2
            out.append(re.sub(r'[^\n]', ' ', text[i:j]))
            i = j
        elif c in '"\'':
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == '\\' else 1
            out.append(' ' * (j + 1 - i))
            i = j + 1
        else:
            out.append(c)
            i += 1
    return ''.join(out)


def long_functions(path, limit):
    code = code_only(path.read_text())
    stack, found = [], []  # stack: (kind, line, name)
    line = 1
    for i, c in enumerate(code):
        if c == '\n':
            line += 1
        elif c == '{':
            in_function = any(k == 'fn' for k, _, _ in stack)
            before = code[max(0, i - 400):i].rstrip()
            is_fn = not in_function and re.search(r'(\)|\bconst|\boverride|\bnoexcept|\bfinal)$',
                                                 before)
            name = ''
            if is_fn:
                # the signature: what follows the last statement or block before the brace
                sig = re.split(r'[;{}]', before)[-1]
                m = re.findall(r'([A-Za-z_][\w:~]*)\s*\(', sig)
                name = m[-1] if m else '?'
                # a constructor's initialiser list: the name is the one before the ':'
                head = sig[:sig.rfind(')')]
                m2 = re.search(r'([A-Za-z_][\w:~]*)\s*\([^()]*\)\s*:[^:]', sig)
                if m2 and ':' in head:
                    name = m2.group(1)
            stack.append(('fn' if is_fn else 'block', line, name))
        elif c == '}' and stack:
            kind, start, name = stack.pop()
            if kind == 'fn' and line - start + 1 > limit:
                found.append((path, start, name, line - start + 1))
    return found


def main():
    limit = int(sys.argv[1])
    found = []
    for d in sys.argv[2:]:
        for p in sorted(pathlib.Path(d).rglob('*')):
            if p.suffix in ('.cpp', '.hpp'):
                found += long_functions(p, limit)
    for path, start, name, n in found:
        print(f'{path}:{start}: {name} is {n} lines (at most {limit})')
    if not found:
        print(f'no function longer than {limit} lines in {" ".join(sys.argv[2:])}')
    return 1 if found else 0


if __name__ == '__main__':
    sys.exit(main())
