"""gymnasium's env contract (gym_contract.py): here without gymnasium, where haif's envs stand on
their own, and in a fresh interpreter with the gymnasium stand-in (standin/), where they are a
gymnasium.Env and a gymnasium.vector.VectorEnv that gymnasium's wrappers wrap."""
import os
import subprocess
import sys
import unittest

import haif  # noqa: F401  (fails here, not in the cases, when the module is missing)
import support
from gym_contract import EnvContract, VectorContract  # noqa: F401  (run here, without gymnasium)


class WithGymnasiumStandIn(unittest.TestCase):
    def test_contract_with_gymnasium(self):
        environment = dict(os.environ, HAIF_EXPECT_GYMNASIUM="1", PYTHONPATH=os.pathsep.join(
            [os.path.join(support.HERE, "standin"), support.HERE, os.environ.get("PYTHONPATH", "")]))
        result = subprocess.run([sys.executable, "-m", "unittest", "gym_contract"], cwd=support.HERE,
                                capture_output=True, text=True, env=environment)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("OK", result.stderr)
        self.assertNotIn("skipped", result.stderr)


if __name__ == "__main__":
    unittest.main()
