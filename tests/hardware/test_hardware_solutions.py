"""Every worked solution of notebook 05 runs and gives the numbers the notebook states."""
from __future__ import annotations

import pytest

from article_kit.hardware import bolt_o_phones, solutions


def test_second_product_file(tmp_path):
    pro, net, be = solutions.second_product(tmp_path)
    assert pro.name == "Bolt-o-Phones Pro" and float(pro.msrp) == 149.0 and float(pro.volume) == 10000
    assert float(pro.bom_per_unit()) == pytest.approx(32.1625 + 6.50)
    assert float(pro.development_cost()) == pytest.approx(357500 / 9 * 12 - 20000 / 9 * 12 + 20000)  # 470,000
    assert net["direct"] == pytest.approx(262351.29, abs=0.01) and net["online"] > 0 > net["retail"]
    assert be["retail"] == pytest.approx(20118.9, abs=0.1)


def test_retail_break_even_price():
    msrp = solutions.retail_break_even_msrp()
    assert msrp == pytest.approx((71.5 + 5.5 + 66.4914125) / 0.6, abs=1e-6)      # $239.15
    assert float(bolt_o_phones().with_parameters({"product.msrp": msrp}).net_profit("retail")) == pytest.approx(0, abs=1e-6)
