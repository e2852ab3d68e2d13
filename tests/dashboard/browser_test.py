#!/usr/bin/python3
"""The dashboard in a real browser: headless Chromium driven by Selenium.

--mode twin:  `lmsim dashboard --twin --record FILE`; the page loads with no
              internet, its plots update, kp is changed in the parameter table
              and the firmware's reply shows in the log, `go` makes the robot
              drive on the track view, a second tab watches and closes without
              changing anything, `stop`; then `lmsim replay FILE --expect-match`
              accepts the recording. Prints the page's update rate and the
              latency from a firmware row's arrival to its plot.
--mode board: `lmsim board` flashed by `make flash` (avrdude through Optiboot),
              then `lmsim dashboard --board --flash-file` with that flash: the
              page sees the firmware boot, its bench inputs reach the sensors
              and the sonar, and a command typed in the page is answered.
Exit 77 (ctest: skipped) when Chromium, chromedriver or Selenium is missing.
"""
import argparse
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import urllib.request

try:
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service
    from selenium.webdriver.common.by import By
    from selenium.webdriver.common.keys import Keys
except ImportError:
    print("SKIP: python3-selenium is not installed (toolchain/install-deps.sh)")
    sys.exit(77)

CHROMIUM, CHROMEDRIVER = "/usr/bin/chromium", "/usr/bin/chromedriver"


def fail(msg, dash=None):
    print("FAIL:", msg)
    if dash is not None:
        dash.dump()
    sys.exit(1)


class Dashboard:
    """lmsim dashboard as a child process; its URL from the first stdout line."""

    def __init__(self, lmsim, args, tmp):
        self.err_path = os.path.join(tmp, "dashboard.err")
        self.proc = subprocess.Popen([lmsim, "dashboard", "--listen", "127.0.0.1:0"] + args,
                                     stdout=subprocess.PIPE, stderr=open(self.err_path, "w"), text=True)
        self.url = self.proc.stdout.readline().strip()
        if not self.url.startswith("http://"):
            self.proc.wait(10)
            fail(f"lmsim dashboard printed no URL (exit {self.proc.returncode})", self)

    def post(self, path, body):
        req = urllib.request.Request(self.url + path.lstrip("/"), data=json.dumps(body).encode(),
                                     headers={"Content-Type": "application/json"})
        try:
            with urllib.request.urlopen(req, timeout=5) as r:
                return r.status, json.loads(r.read())
        except urllib.error.HTTPError as e:
            return e.code, json.loads(e.read())

    def stop(self):
        self.proc.send_signal(signal.SIGTERM)
        try:
            return self.proc.wait(30)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            fail("lmsim dashboard did not stop within 30 s of SIGTERM", self)

    def dump(self):
        print("--- lmsim dashboard stderr:")
        print(open(self.err_path).read()[-4000:])


def browser():
    opts = webdriver.ChromeOptions()
    opts.binary_location = CHROMIUM
    for a in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
              "--window-size=1500,1150", "--proxy-server=direct://", "--proxy-bypass-list=*"):
        opts.add_argument(a)
    return webdriver.Chrome(service=Service(CHROMEDRIVER), options=opts)


def wait_until(what, cond, timeout_s, dash):
    end = time.time() + timeout_s
    while time.time() < end:
        v = cond()
        if v:
            return v
        time.sleep(0.1)
    fail(f"{what} (waited {timeout_s} s)", dash)


def lm(driver, expr):
    return driver.execute_script(f"return {expr};")


def log_text(driver):
    return driver.find_element(By.ID, "log").text


def set_param(driver, dash, name, value):
    field = wait_until(f"the parameter table has {name}",
                       lambda: driver.find_elements(By.CSS_SELECTOR, f'input[data-param="{name}"]'), 20, dash)[0]
    field.click()
    field.send_keys(Keys.CONTROL, "a")
    field.send_keys(value, Keys.ENTER)


def stats(driver):
    d = driver.find_element(By.ID, "stats")
    return {k: float(d.get_attribute(f"data-{k}") or "nan")
            for k in ("rows-per-s", "redraws-per-s", "latency-p50-ms", "latency-p95-ms")}


def open_page(a, tmp, kind, args):
    """lmsim dashboard --KIND ARGS and a browser on its page, once the page has its hello."""
    dash = Dashboard(a.lmsim, [f"--{kind}"] + args + ["--elf", os.path.join(a.avr_bin, "linemaster.elf")], tmp)
    driver = browser()
    driver.get(dash.url)
    wait_until("the page got the session's hello", lambda: lm(driver, "window.lm && window.lm.hello"), 20, dash)
    if lm(driver, "lm.hello.kind") != kind:
        fail(f"hello.kind is not {kind}", dash)
    return dash, driver


def run_twin(a, tmp):
    record = os.path.join(tmp, "session.log")
    dash, driver = open_page(a, tmp, "twin", ["--record", record, "--exit-after-s", "200"])
    try:
        # Nothing from the internet: every script and stylesheet came from lmsim.
        for src in lm(driver, "[...document.querySelectorAll('script[src],link[href]')].map(e => e.src || e.href)"):
            if not src.startswith(dash.url):
                fail(f"the page loads {src} from elsewhere", dash)
        wait_until("telemetry rows reach the plots", lambda: lm(driver, "lm.rows > 50 && lm.draws > 5"), 30, dash)
        n_plot = lm(driver, "document.querySelectorAll('.uplot').length")
        if n_plot != 4:
            fail(f"{n_plot} plots on the page, expected 4", dash)

        set_param(driver, dash, "kp", "123.5")
        wait_until("the firmware's reply to set kp in the log", lambda: "OK kp=123.500" in log_text(driver), 10, dash)
        wait_until("the table shows kp's new value",
                   lambda: driver.find_element(By.CSS_SELECTOR, 'input[data-param="kp"]').get_attribute("value")
                   == "123.500", 5, dash)
        print("kp set in the page: firmware answered 'OK kp=123.500'")
        set_param(driver, dash, "kp", "5000")
        wait_until("the firmware's refusal of kp 5000 in the log", lambda: "ERR" in log_text(driver), 10, dash)
        wait_until("the table shows the value kept after the refusal",
                   lambda: driver.find_element(By.CSS_SELECTOR, 'input[data-param="kp"]').get_attribute("value")
                   == "123.500", 5, dash)

        driver.find_element(By.CSS_SELECTOR, 'button[data-cmd="go"]').click()
        wait_until("the robot follows the line after go", lambda: lm(driver, "lm.state") == "FOLLOW", 10, dash)
        x0 = lm(driver, "lm.pose && [lm.pose.x, lm.pose.y]")
        time.sleep(3)

        # A second tab watches, then closes: the robot drives on as before.
        first = driver.current_window_handle
        driver.switch_to.new_window("tab")
        driver.get(dash.url)
        wait_until("the second tab gets rows", lambda: lm(driver, "window.lm && lm.rows > 20"), 20, dash)
        driver.close()
        driver.switch_to.window(first)
        rows_before = lm(driver, "lm.rows")
        time.sleep(3)
        if lm(driver, "lm.rows") <= rows_before + 50:
            fail("the first tab stopped getting rows after the second closed", dash)
        if lm(driver, "lm.state") not in ("FOLLOW", "DETECT", "AVOID", "RECOVER"):
            fail(f"closing a tab changed the robot: state {lm(driver, 'lm.state')}", dash)
        x1 = lm(driver, "[lm.pose.x, lm.pose.y]")
        moved = ((x1[0] - x0[0]) ** 2 + (x1[1] - x0[1]) ** 2) ** 0.5
        if moved < 30:
            fail(f"the robot moved {moved:.1f} cm in 6 s on the track view", dash)
        if lm(driver, "lm.path.length") < 20:
            fail("no path drawn on the track view", dash)
        print(f"go: the robot drove {moved:.0f} cm in 6 s on the track view")
        time.sleep(2)
        s = stats(driver)
        print("page: {rows-per-s:.0f} rows/s, {redraws-per-s:.0f} redraws/s, firmware row to plot "
              "{latency-p50-ms:.0f} ms median, {latency-p95-ms:.0f} ms 95th percentile".format(**s))
        if not (s["rows-per-s"] > 10 and s["redraws-per-s"] > 5):
            fail(f"the page does not update: {s}", dash)
        if a.screenshot:
            driver.save_screenshot(a.screenshot)
            print("screenshot:", a.screenshot)
        driver.find_element(By.CSS_SELECTOR, 'button[data-cmd="stop"]').click()
        wait_until("the robot stops", lambda: lm(driver, "lm.state") == "IDLE", 10, dash)
    finally:
        driver.quit()
    code, reply = dash.post("/api/command", {"line": "go\nstop"})
    if code != 400 or "line end" not in reply.get("error", ""):
        fail(f"a two-line command was not refused: {code} {reply}", dash)
    if dash.stop() != 0:
        fail(f"lmsim dashboard exited {dash.proc.returncode}", dash)
    rep = subprocess.run([a.lmsim, "replay", record, "--expect-match", "--elf", os.path.join(a.avr_bin, "linemaster.elf")],
                         capture_output=True, text=True, timeout=120)
    print("replay of the recording:", (rep.stdout + rep.stderr).strip().splitlines()[-1:])
    if rep.returncode != 0:
        print(rep.stdout[-3000:], rep.stderr[-3000:])
        fail("lmsim replay --expect-match refused the dashboard's recording")


def flash_with_make(a, tmp):
    """lmsim board with a blank application, `make flash` to it, the flash it keeps."""
    port, flash = os.path.join(tmp, "nano"), os.path.join(tmp, "flash.hex")
    board = subprocess.Popen([a.lmsim, "board", "--bootloader", os.path.join(a.avr_bin, "optiboot_atmega328.hex"),
                              "--link", port, "--flash-file", flash, "--exit-after-s", "300"],
                             stdout=subprocess.DEVNULL, stderr=open(os.path.join(tmp, "board.err"), "w"))
    try:
        for _ in range(100):
            if os.path.islink(port):
                break
            time.sleep(0.1)
        env = {k: v for k, v in os.environ.items() if k not in ("MAKEFLAGS", "MFLAGS", "MAKELEVEL")}
        t0 = time.time()
        r = subprocess.run(["make", "-C", a.source, "--no-print-directory", "flash", f"PORT={port}"],
                           capture_output=True, text=True, timeout=180, env=env)
        if r.returncode != 0 or "bytes of flash verified" not in r.stdout + r.stderr:
            print(r.stdout[-3000:], r.stderr[-3000:])
            fail("make flash to lmsim board failed")
        print(f"make flash to lmsim board: verified in {time.time() - t0:.1f} s")
    finally:
        board.send_signal(signal.SIGTERM)
        board.wait(30)
    return flash


def run_board(a, tmp):
    if not shutil.which("avrdude"):
        print("SKIP: avrdude is not installed (toolchain/install-deps.sh)")
        sys.exit(77)
    flash = flash_with_make(a, tmp)
    dash, driver = open_page(a, tmp, "board", ["--flash-file", flash, "--exit-after-s", "120"])
    try:
        if not driver.find_element(By.ID, "bench").is_displayed():
            fail("the bench inputs are not shown for --board", dash)
        wait_until("the flashed firmware boots and streams", lambda: lm(driver, "lm.rows > 10"), 30, dash)
        if "# LineMaster" not in log_text(driver):
            fail("the boot banner is not in the log", dash)
        driver.execute_script("const s = document.getElementById('ir-left'); s.value = 3000;"
                              "s.dispatchEvent(new Event('change'));")
        wait_until("the left sensor reads the bench's 3000 mV (613 counts)",
                   lambda: lm(driver, "lm.lastRow && Math.abs(lm.lastRow.fl - 613) <= 3"), 10, dash)
        dist = driver.find_element(By.ID, "distance")
        dist.send_keys("15", Keys.ENTER)
        driver.execute_script("document.getElementById('distance').dispatchEvent(new Event('change'));")
        wait_until("the sonar reads the bench's 15 cm",
                   lambda: lm(driver, "lm.lastRow && lm.lastRow.d !== null && Math.abs(lm.lastRow.d - 150) < 10"),
                   10, dash)
        box = driver.find_element(By.ID, "command")
        box.send_keys("status", Keys.ENTER)
        wait_until("the firmware answers status typed in the page", lambda: "OK state=IDLE" in log_text(driver), 10, dash)
        print("bench: IR 3000 mV -> 613 counts, sonar 15 cm -> ~150 mm, status answered")
        if a.screenshot:
            driver.save_screenshot(a.screenshot)
    finally:
        driver.quit()
    if dash.stop() != 0:
        fail(f"lmsim dashboard exited {dash.proc.returncode}", dash)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--lmsim", required=True)
    p.add_argument("--avr-bin", required=True)
    p.add_argument("--source", required=True)
    p.add_argument("--mode", choices=("twin", "board"), required=True)
    p.add_argument("--screenshot")
    a = p.parse_args()
    for exe in (CHROMIUM, CHROMEDRIVER):
        if not os.path.exists(exe):
            print(f"SKIP: {exe} is missing (apt-get install chromium chromium-driver, or toolchain/install-deps.sh)")
            sys.exit(77)
    tmp = tempfile.mkdtemp(prefix="lm-dashboard-")
    try:
        (run_twin if a.mode == "twin" else run_board)(a, tmp)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print("PASS")


if __name__ == "__main__":
    main()
