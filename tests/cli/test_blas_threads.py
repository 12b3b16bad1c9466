"""The command line runs OpenBLAS on one thread unless the user says otherwise."""

import json
import os
import subprocess
import sys

PROBE = ("import json, airship_cli.cli, numpy, threadpoolctl; "
         "print(json.dumps({'env': __import__('os').environ.get('OPENBLAS_NUM_THREADS'), "
         "'threads': [p['num_threads'] for p in threadpoolctl.threadpool_info() if p['user_api'] == 'blas']}))")


def _probe(**env) -> dict:
    clean = {k: v for k, v in os.environ.items() if k not in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS",
                                                               "MKL_NUM_THREADS")}
    out = subprocess.run([sys.executable, "-c", PROBE], env={**clean, **env}, capture_output=True, text=True,
                         check=True)
    return json.loads(out.stdout)


def test_the_cli_starts_openblas_with_one_thread():
    probe = _probe()
    assert probe["env"] == "1"
    assert probe["threads"] and all(n == 1 for n in probe["threads"])


def test_a_users_blas_thread_setting_wins():
    probe = _probe(OPENBLAS_NUM_THREADS="2")
    assert probe["env"] == "2"
    assert all(n == 2 for n in probe["threads"])
