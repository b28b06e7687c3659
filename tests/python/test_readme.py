"""The README's Python example, run as it stands: it writes a PNG."""
import os
import subprocess
import sys

from conftest import ROOT

MARK = '<!-- python-example -->'


def example():
    text = open(os.path.join(ROOT, 'README.md')).read()
    assert text.count(MARK) == 1
    block = text.split(MARK, 1)[1].lstrip('\n')
    assert block.startswith('```python\n')
    return block[len('```python\n'):block.index('\n```')]


def test_readme_example(tmp_path):
    code = example()
    (tmp_path / 'example.py').write_text(code)
    env = dict(os.environ, PYTHONPATH=os.path.join(ROOT, 'runtime', 'python'))
    subprocess.run([sys.executable, 'example.py'], cwd=str(tmp_path), env=env, check=True)
    png = (tmp_path / 'path.png').read_bytes()
    assert png[:8] == b'\x89PNG\r\n\x1a\n' and len(png) > 1000
