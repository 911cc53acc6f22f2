#!/usr/bin/env python3
"""Drives the console's page in headless Chromium over the DevTools protocol (--remote-debugging-
pipe: JSON messages separated by NUL on fds 3 and 4; the standard library only). For each case
it opens the page with ?autostart=, which presses the page's own Start button, reads what the
page shows (window.consoleCheck()) until the run ends, and keeps two screenshots: one while the
run goes on, one at its end.

Usage: console_in_browser.py CHROMIUM PROFILE SHOT_DIR NAME=URL[=NEED] ...
NEED: captures (the gallery must fill) or ink (the paper must be drawn on).
Exit 0 when every case ended with exit 0, a report link, force points and what it needs."""
import base64
import fcntl
import json
import os
import select
import subprocess
import sys
import time


class Browser:
    def __init__(self, chromium, profile):
        # Every pipe end moved above fd 10 first, so placing two of them at 3 and 4 (where
        # Chromium reads commands and writes replies) clobbers none of them.
        high = lambda fd: (fcntl.fcntl(fd, fcntl.F_DUPFD_CLOEXEC, 10), os.close(fd))[0]
        to_browser_r, self.to_browser = map(high, os.pipe())
        self.from_browser, from_browser_w = map(high, os.pipe())
        os.dup2(to_browser_r, 3)
        os.dup2(from_browser_w, 4)
        flags = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
                 '--disable-background-networking', '--disable-component-update',
                 '--disable-sync', '--user-data-dir=' + profile, '--window-size=1280,1100',
                 '--remote-debugging-pipe', 'about:blank']
        self.proc = subprocess.Popen([chromium] + flags, pass_fds=(3, 4),
                                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        for fd in (3, 4, to_browser_r, from_browser_w):
            os.close(fd)
        self.next_id = 0
        self.buffer = b''

    def call(self, method, params=None, session=None, timeout=30.0):
        self.next_id += 1
        msg = {'id': self.next_id, 'method': method, 'params': params or {}}
        if session:
            msg['sessionId'] = session
        os.write(self.to_browser, json.dumps(msg).encode() + b'\0')
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            while b'\0' in self.buffer:
                raw, self.buffer = self.buffer.split(b'\0', 1)
                reply = json.loads(raw)
                if reply.get('id') == self.next_id:
                    if 'error' in reply:
                        raise RuntimeError(f'{method}: {reply["error"]}')
                    return reply.get('result', {})
            ready, _, _ = select.select([self.from_browser], [], [], 1.0)
            if ready:
                chunk = os.read(self.from_browser, 1 << 20)
                if not chunk:
                    raise RuntimeError('chromium closed the pipe')
                self.buffer += chunk
        raise RuntimeError(f'{method}: no reply in {timeout} s')

    def close(self):
        try:
            self.call('Browser.close', timeout=5)
        except Exception:
            pass
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()


def check_case(browser, shots, name, url, need):
    target = browser.call('Target.createTarget', {'url': url})['targetId']
    session = browser.call('Target.attachToTarget', {'targetId': target, 'flatten': True})['sessionId']

    def page_check():
        r = browser.call('Runtime.evaluate', {
            'expression': "window.consoleCheck ? JSON.stringify(window.consoleCheck()) : 'null'",
            'returnByValue': True}, session)
        return json.loads(r.get('result', {}).get('value') or 'null')

    def screenshot(file):
        # Three quarters of the 1280 px window: small enough to commit (docs/).
        clip = {'x': 0, 'y': 0, 'width': 1280, 'height': 1000, 'scale': 0.75}
        data = browser.call('Page.captureScreenshot', {'format': 'png', 'clip': clip},
                            session)['data']
        with open(os.path.join(shots, file), 'wb') as f:
            f.write(base64.b64decode(data))

    during_taken, check = False, None
    deadline = time.monotonic() + 300
    while time.monotonic() < deadline:
        check = page_check()
        if check:
            state = check.get('state')
            # The page may first show the previous run (its snapshot): only the run this page
            # started counts.
            mine = bool(check.get('mine')) and check.get('run') == check.get('mine')
            if not mine:
                time.sleep(0.1)
                continue
            shown = int(check.get('captures', 0)) >= 2 if need == 'captures' else \
                int(check.get('ink', 0)) >= 1500
            if state == 'running' and shown and not during_taken:
                screenshot(f'{name}_running.png')
                during_taken = True
            if state == 'ended':
                break
        time.sleep(0.2)
    time.sleep(0.5)  # the last redraw (the page redraws 10 times a second)
    check = page_check()
    screenshot(f'{name}_ended.png')
    if not during_taken:  # the run was quicker than a poll: the end shows the same panels
        screenshot(f'{name}_running.png')
    problems = []
    if not check or check.get('state') != 'ended' or check.get('run') != check.get('mine'):
        problems.append(f'the run did not end in time (page: {check})')
    else:
        if check.get('exit') != '0':
            problems.append(f"exit {check.get('exit')}")
        if not check.get('report'):
            problems.append('no report link')
        if int(check.get('points', 0)) == 0:
            problems.append('the force chart has no points')
        if need == 'captures' and int(check.get('captures', 0)) == 0:
            problems.append('the capture gallery is empty')
        if need == 'ink' and int(check.get('ink', 0)) == 0:
            problems.append('the paper has no ink')
    browser.call('Target.closeTarget', {'targetId': target})
    return problems, check


def main():
    chromium, profile, shots = sys.argv[1:4]
    browser = Browser(chromium, profile)
    status = 0
    try:
        browser.call('Browser.getVersion', timeout=60)
        for case in sys.argv[4:]:
            name, url, need = case.split('=', 1)[0], *case.split('=', 1)[1].rsplit('=', 1)
            problems, check = check_case(browser, shots, name, url, need)
            if problems:
                print(f'FAIL: {name}: ' + '; '.join(problems))
                status = 1
            else:
                print(f"ok: {name}: {check['points']} force points, {check['captures']} captures, "
                      f"{check['ink']} ink points, exit {check['exit']}, report {check['report']} "
                      f"(screenshots {shots}/{name}_*.png)")
    finally:
        browser.close()
    return status


if __name__ == '__main__':
    sys.exit(main())
