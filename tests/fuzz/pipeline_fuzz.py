#!/usr/bin/env python3
"""Mutation fuzzing of the whole pipeline: parse, check, lower, compile with
LLVM, run the script, build the scene, render a few pixels.

The libFuzzer target (ParserFuzzer.cpp) covers the lexer and parser on raw
bytes; this one starts from the project's own scenes (the lit suite, the
showcase, the benchmark), so most of its inputs parse and go on to the later
stages, where a crash would otherwise hide. Each case is a scene with one to
three token-level mutations (a token deleted, doubled, swapped with a later
one, replaced by a token of another scene or by an awkward value, or a line
doubled), rendered with

    imaginc --jit --no-cache --size 16x12 --threads 1 --max-loop 100000

(the loop limit keeps a mutated loop bound from running for minutes), a
quarter of them motion-blurred (--clock 1 --shutter 0.5, 2 to 4 instants,
4 samples a pixel). A case
fails when imaginc
  - dies of a signal (a crash or an abort),
  - runs past --timeout seconds (a hang),
  - exits non-zero without an error message, or
  - exits non-zero and leaves the picture behind (it must be whole or absent).
Cases are drawn from --seed alone, so a run is repeatable; failing inputs are
kept in --work with imaginc's messages.

  pipeline_fuzz.py --imaginc BIN --root SRC --cases N [--seed S] [--work DIR]
  pipeline_fuzz.py --check-classifier
"""
import argparse
import glob
import os
import random
import re
import resource
import shutil
import subprocess
import sys

TOKEN = re.compile(r'"(?:[^"\\\n]|\\.)*"|[A-Za-z_#][A-Za-z_0-9]*|\d+\.?\d*(?:[eE][-+]?\d+)?|\S')

# Values and words that stress the later stages: huge, tiny and special
# numbers, every bracket, operators, keywords of statements and objects, and
# user texture functions that do not parse or divide by zero.
AWKWARD = ['1e308', '-1e308', '0', '-0', '1e-320', '4294967296', '99999999999999999999', '1e400',
           '(', ')', '{', '}', '[', ']', ',', ';', '.', '-', '*', '/', '%', '^', '?', ':', '=', '==', '!',
           'clock', 'declare', 'template', 'for', 'if', 'else', 'print', 'nan',
           '""', '"x"', '"sin(x"', '"1/0"', '"x+y+z"',
           'union', 'intersection', 'difference', 'composite', 'sphere', 'box', 'torus', 'prism',
           'sor', 'text', 'cone', 'cylinder', 'transform', 'texture', 'material', 'bump', 'noise', 'fog']

# Inputs that are meant to exhaust a resource (their own tests set the limits).
SKIP = ('out-of-memory',)


def corpus(root):
    patterns = ('tests/lit/**/*.img', 'scenes/**/*.img', 'bench/scenes/*.img')
    files = sorted({f for p in patterns for f in glob.glob(os.path.join(root, p), recursive=True)})
    return [f for f in files if os.path.getsize(f) < 20000 and not any(s in f for s in SKIP)]


def mutate(rng, text, pool):
    for _ in range(rng.randint(1, 3)):
        spans = [m.span() for m in TOKEN.finditer(text)]
        if not spans:
            break
        a, b = spans[rng.randrange(len(spans))]
        r = rng.random()
        if r < 0.25:
            text = text[:a] + text[b:]
        elif r < 0.45:
            text = text[:a] + rng.choice(AWKWARD) + text[b:]
        elif r < 0.65:
            text = text[:a] + rng.choice(pool) + text[b:]
        elif r < 0.75:
            text = text[:a] + text[a:b] + ' ' + text[a:b] + text[b:]
        elif r < 0.85:
            c, d = spans[rng.randrange(len(spans))]
            if c > b:
                text = text[:a] + text[c:d] + text[b:c] + text[a:b] + text[d:]
        else:
            lines = text.split('\n')
            lines.insert(rng.randrange(len(lines)), rng.choice(lines))
            text = '\n'.join(lines)
    return text


def classify(returncode, stderr, timed_out, picture_left):
    """What is wrong with one run, or None."""
    if timed_out:
        return 'hang'
    if returncode < 0 or returncode >= 128:
        return 'crash'
    if returncode != 0 and 'error' not in stderr:
        return 'silent-failure'
    if returncode != 0 and picture_left:
        return 'partial-output'
    return None


def check_classifier():
    cases = [((0, '', False, True), None),
             ((1, 'x.img:3:4: error: bad', False, False), None),
             ((-11, '', False, False), 'crash'),
             ((134, 'terminate called', False, False), 'crash'),
             ((0, '', True, False), 'hang'),
             ((1, '', False, False), 'silent-failure'),
             ((1, 'x.img: error: cannot write', False, True), 'partial-output')]
    for args, want in cases:
        got = classify(*args)
        if got != want:
            print('classify%r = %r, want %r' % (args, got, want))
            return 1
    print('classifier: %d cases as expected' % len(cases))
    return 0


def limit_memory():
    # A mutated scene may ask for far more than the machine has: imaginc must
    # then stop with a message, which this limit makes happen sooner.
    resource.setrlimit(resource.RLIMIT_AS, (4 << 30, 4 << 30))


def main():
    p = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    p.add_argument('--imaginc')
    p.add_argument('--root')
    p.add_argument('--cases', type=int, default=200)
    p.add_argument('--seed', type=int, default=1)
    p.add_argument('--work', default='pipeline-fuzz')
    p.add_argument('--timeout', type=float, default=30)
    p.add_argument('--check-classifier', action='store_true')
    args = p.parse_args()
    if args.check_classifier:
        return check_classifier()
    if not args.imaginc or not args.root:
        p.error('--imaginc and --root are needed')

    rng = random.Random(args.seed)
    files = corpus(args.root)
    if not files:
        print('pipeline_fuzz: no scenes under %s' % args.root)
        return 1
    pool = []
    for f in rng.sample(files, min(60, len(files))):
        pool += TOKEN.findall(open(f, errors='replace').read())
    shutil.rmtree(args.work, ignore_errors=True)
    os.makedirs(args.work)
    env = dict(os.environ, IMAGINC_CACHE_DIR='off')
    fonts = '/usr/share/fonts/truetype/dejavu'
    findings = []
    stages = {'error': 0, 'rendered': 0}
    # Most lit inputs print and have no camera: scenes with one are drawn more
    # often, so that more cases get as far as the render.
    scenes = [f for f in files if 'camera' in open(f, errors='replace').read()] or files
    for n in range(args.cases):
        origin = rng.choice(scenes if rng.random() < 0.7 else files)
        text = mutate(rng, open(origin, errors='replace').read(), pool)
        scene = os.path.join(args.work, 'case.img')
        picture = os.path.join(args.work, 'case.png')
        with open(scene, 'w') as out:
            out.write(text)
        if os.path.exists(picture):
            os.remove(picture)
        cmd = [args.imaginc, '--jit', '--no-cache', '--size', '16x12', '--threads', '1', '--max-loop', '100000',
               '-I', os.path.dirname(origin), '-I', os.path.join(args.root, 'bench', 'scenes'), '-I', fonts,
               scene, '-o', picture]
        # A quarter of the cases with motion blur: the scene built at a few
        # instants of an exposure (each a run of the script, the static
        # constructs replayed).
        if rng.random() < 0.25:
            cmd += ['--clock', '1', '--shutter', '0.5', '--motion-steps', str(rng.choice([2, 3, 4])), '--spp', '4']
        timed_out = False
        try:
            run = subprocess.run(cmd, capture_output=True, timeout=args.timeout, env=env, preexec_fn=limit_memory)
            returncode, stderr = run.returncode, run.stderr.decode(errors='replace')
        except subprocess.TimeoutExpired:
            returncode, stderr, timed_out = 0, '', True
        kind = classify(returncode, stderr, timed_out, os.path.exists(picture))
        stages['rendered' if returncode == 0 and not timed_out else 'error'] += 1
        if kind:
            keep = os.path.join(args.work, '%s-%d.img' % (kind, n))
            shutil.copy(scene, keep)
            with open(keep + '.txt', 'w') as out:
                out.write('from %s\nexit status %d\n%s' % (origin, returncode, stderr[-4000:]))
            findings.append((kind, keep, origin))
            print('%s: %s (a mutation of %s)' % (kind, keep, os.path.relpath(origin, args.root)), flush=True)
    print('pipeline_fuzz: %d cases (seed %d): %d rendered, %d refused with an error, %d findings'
          % (args.cases, args.seed, stages['rendered'], stages['error'], len(findings)))
    return 1 if findings else 0


if __name__ == '__main__':
    sys.exit(main())
