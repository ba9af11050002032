"""The console in a real browser (headless Chromium through Selenium): the paper's first case typed into
the chat, the camera picture changing, the diff of the change, undo as a supervisor, and a user who is
offered no undo and refused by the API. A screenshot of each stage goes to test-artifacts/web/."""

from __future__ import annotations

import shutil
import tempfile

import pytest

from machine import missing
from web_helpers import ARTIFACTS, close, serve

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
CHROMEDRIVER = shutil.which("chromedriver")
if CHROMIUM is None or CHROMEDRIVER is None:
    missing("headless Chromium", "Debian: apt-get install chromium chromium-driver")

from selenium import webdriver  # noqa: E402  (only once Chromium is known to be there)
from selenium.common.exceptions import StaleElementReferenceException  # noqa: E402
from selenium.webdriver.chrome.service import Service  # noqa: E402
from selenium.webdriver.common.by import By  # noqa: E402
from selenium.webdriver.common.keys import Keys  # noqa: E402
from selenium.webdriver.support.ui import WebDriverWait  # noqa: E402

CHANGE = "When you pass me the knife replace move the knife forward with move the knife toward me."
FLAGS = ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--disable-dev-shm-usage", "--window-size=1440,1000")


@pytest.fixture
def browser(request):
    profile = tempfile.mkdtemp(prefix="minidiarc-chromium-")
    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for flag in FLAGS + (f"--user-data-dir={profile}",):
        options.add_argument(flag)
    driver = webdriver.Chrome(service=Service(executable_path=CHROMEDRIVER), options=options)
    try:
        yield driver
        report = getattr(request.node, "report_call", None)
        if report is not None and report.failed:     # what the page showed when it went wrong
            shot(driver, f"failed-{request.node.name}")
            (ARTIFACTS / f"failed-{request.node.name}.txt").write_text(
                driver.find_element(By.TAG_NAME, "body").text, encoding="utf-8")
    finally:
        driver.quit()
        shutil.rmtree(profile, ignore_errors=True)


@pytest.fixture
def console(tmp_path):
    s = serve(tmp_path)
    try:
        yield s
    finally:
        close(s)


def waiting(driver) -> WebDriverWait:
    """Waits that look again when the page replaced what they looked at (the goals table, the script's
    table are rebuilt as events come)."""
    return WebDriverWait(driver, 60, ignored_exceptions=(StaleElementReferenceException,))


def text_of(driver, element_id: str) -> str:
    return waiting(driver).until(lambda d: d.find_element(By.ID, element_id).text or " ")


def shot(driver, name: str) -> None:
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    assert driver.save_screenshot(str(ARTIFACTS / f"{name}.png"))


def say(driver, wait, text: str) -> str:
    """Type ``text`` into the chat, press Enter, and return the robot's reply once it has come."""
    before = len(driver.find_elements(By.CSS_SELECTOR, "#chat li.robot"))
    box = driver.find_element(By.ID, "say-text")
    box.send_keys(text, Keys.ENTER)

    def replied(d):
        robots = d.find_elements(By.CSS_SELECTOR, "#chat li.robot")
        if len(robots) > before and "pending" not in robots[-1].get_attribute("class"):
            return robots[-1].text
        return False
    reply = wait.until(replied)
    return reply.removeprefix("robot").strip()


def picture_seq(driver) -> int:
    return int(driver.find_element(By.ID, "camera-img").get_attribute("data-seq") or 0)


def test_the_first_case_in_a_browser(console, browser):
    wait = waiting(browser)
    browser.get(console.server.url)
    wait.until(lambda d: d.find_element(By.ID, "role").text == "supervisor")
    wait.until(lambda d: picture_seq(d) > 0 and d.execute_script(
        "const i = document.getElementById('camera-img'); return i.complete && i.naturalWidth > 0"))
    wait.until(lambda d: d.find_element(By.ID, "connection").text == "live")
    labels = {e.text for e in browser.find_elements(By.CSS_SELECTOR, "#camera-labels span")}
    assert {"knife", "brad"} <= labels
    shot(browser, "1-loaded")

    first_picture = picture_seq(browser)
    reply = say(browser, wait, "Pass me the knife.")
    assert reply.lower().startswith("ok")
    wait.until(lambda d: picture_seq(d) > first_picture)
    wait.until(lambda d: "succeeded" in d.find_element(By.CSS_SELECTOR, "#goals tbody tr").text)
    shot(browser, "2-passed-the-knife")

    reply = say(browser, wait, CHANGE)
    assert reply.startswith("Ok") and "toward" in reply
    shot(browser, "3-changed")

    browser.find_element(By.CSS_SELECTOR, '#scripts button[data-name="pass"]').click()
    wait.until(lambda d: d.find_element(By.ID, "script-title").text == "pass")
    deleted = wait.until(lambda d: d.find_elements(By.CSS_SELECTOR, "#history .diff .del"))
    added = browser.find_elements(By.CSS_SELECTOR, "#history .diff .add")
    assert [e.text for e in deleted] == ["-  - moveObj(?act1,?obj,forward)"]
    assert [e.text for e in added] == ["+  - moveObj(?act1,?obj,toward(?act2))"]
    assert CHANGE in text_of(browser, "history")
    assert "moveObj(?act1,?obj,toward(?act2))" in text_of(browser, "script-table")
    undo = browser.find_element(By.ID, "undo")
    assert undo.is_displayed()
    shot(browser, "4-diff-of-the-change")

    undo.click()
    wait.until(lambda d: "undid" in d.find_elements(By.CSS_SELECTOR, "#chat li.robot")[-1].text)
    wait.until(lambda d: "moveObj(?act1,?obj,forward)" in d.find_element(By.ID, "script-table").text)
    assert "toward" not in text_of(browser, "script-table")
    shot(browser, "5-undone")

    speaker = browser.find_element(By.ID, "speaker")
    speaker.clear()
    speaker.send_keys("andy", Keys.TAB)
    wait.until(lambda d: d.find_element(By.ID, "role").text == "user")
    assert not browser.find_element(By.ID, "undo").is_displayed()
    assert not browser.find_element(By.ID, "use-old").is_displayed()
    status = browser.execute_async_script("""
        const done = arguments[arguments.length - 1];
        fetch('/api/undo', {method: 'POST', headers: {'Content-Type': 'application/json'},
                            body: JSON.stringify({speaker: 'andy', name: 'pass'})}).then(r => done(r.status));""")
    assert status == 403
    reply = say(browser, wait, CHANGE)
    assert reply.startswith("Sorry")
    assert "moveObj(?act1,?obj,forward)" in text_of(browser, "script-table")
    shot(browser, "6-a-user-sees-no-undo")


def test_html_in_utterances_and_names_shows_as_text(console, browser):
    wait = waiting(browser)
    browser.get(console.server.url)
    wait.until(lambda d: d.find_element(By.ID, "role").text == "supervisor")
    text = "<img src=x onerror=\"document.title='owned'\"><b>bold</b>"
    say(browser, wait, text)
    person = browser.find_elements(By.CSS_SELECTOR, "#chat li.person")[-1]
    assert person.text.endswith(text)
    assert not browser.find_elements(By.CSS_SELECTOR, "#chat img, #chat b, #goals img, #goals b")
    browser.execute_script("openScript('<script>alert(1)</script>', null)")
    error = wait.until(lambda d: d.find_element(By.ID, "script-error").text)
    assert "<script>alert(1)</script>" in error
    assert not browser.find_elements(By.CSS_SELECTOR, "#skills script")
    assert browser.title != "owned"
    shot(browser, "7-html-shows-as-text")


def test_a_step_that_calls_a_script_expands_in_place(tmp_path, browser):
    tidy = {"name": "tidy", "params": [{"act1": "agent"}, {"obj": "object"}],
            "steps": ["pickUp(?act1,?obj)", "releaseObj(?act1,?obj)"]}
    s = serve(tmp_path, scripts=[tidy])
    try:
        wait = waiting(browser)
        browser.get(s.server.url)
        wait.until(lambda d: d.find_elements(By.CSS_SELECTOR, '#scripts button[data-name="tidy"]'))[0].click()
        wait.until(lambda d: d.find_element(By.ID, "script-title").text == "tidy")
        expand = wait.until(lambda d: d.find_elements(By.CSS_SELECTOR, "#script-table .expand"))
        assert len(expand) == 1                      # pickUp is a script; releaseObj a primitive
        expand[0].click()
        nested = wait.until(lambda d: [t for t in d.find_elements(By.CSS_SELECTOR, "#script-table .sub table")
                                       if t.is_displayed()])
        assert "moveObj(?act1,?obj,up)" in nested[0].text and "Pre-Conditions" in nested[0].text
        shot(browser, "8-sub-script-expanded")
        expand[0].click()
        wait.until(lambda d: not d.find_element(By.CSS_SELECTOR, "#script-table .sub").is_displayed())
    finally:
        close(s)
