"""The notebooks' kernels under nbval talk to the test run over Unix sockets of their own
(``tests/conftest.py``), so that two workers starting kernels at once cannot be handed one TCP
port. Windows keeps TCP: ZeroMQ has no Unix sockets there."""

import json
import sys
from pathlib import Path

import nbval.kernel


def test_a_notebooks_kernel_answers_over_its_own_unix_sockets():
    kernels = [nbval.kernel.RunningKernel(nbval.kernel.CURRENT_ENV_KERNEL_NAME) for _ in range(2)]
    try:
        info = [json.loads(Path(k.km.connection_file).read_text()) for k in kernels]
        expected = "tcp" if sys.platform == "win32" else "ipc"
        assert [i["transport"] for i in info] == [expected, expected], info
        if expected == "ipc":
            assert info[0]["ip"] != info[1]["ip"], info
            assert all(Path(f"{i['ip']}-{i['shell_port']}").exists() for i in info), info
        for kernel in kernels:  # each replies on its own channel
            assert kernel.kc.kernel_info(reply=True)["content"]["status"] == "ok"
    finally:
        for kernel in kernels:
            kernel.stop()
