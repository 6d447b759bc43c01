"""Every worked solution of the timeline notebook's exercises runs and gives the numbers derived by hand."""
from article_kit.timeline.solutions import before_linux_1_0, settle_following_week


def test_install_and_debian_came_before_linux_1_0():
    install, debian = before_linux_1_0()
    # February 1993 to 14 March 1994: from 28 Feb 1993, 365 + 14 = 379 days; from 1 Feb, 365 + 28 + 13 = 406
    assert (install.low, install.high, install.verdict) == (379, 406, "holds")
    # 16 August 1993 to 14 March 1994: 210 days
    assert (debian.low, debian.high, debian.verdict) == (210, 210, "holds")


def test_day_dates_would_settle_the_following_week(tmp_path):
    before, after = settle_following_week(tmp_path)
    assert (before.low, before.high, before.verdict) == (-61, 61, "undecidable")
    assert (after.low, after.high, after.verdict) == (7, 7, "holds")
    assert (tmp_path / "linux_timeline_days.csv").exists()
