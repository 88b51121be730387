// launch/picture.py's page in headless Chromium (Debian's, driven by puppeteer-core): the state
// of the page before and after the slider is moved to its last frame, and after the play button
// is pressed once and twice. Prints one JSON object.
//   node picture_page.mjs PICTURE.html
import puppeteer from "puppeteer-core";

const browser = await puppeteer.launch({
  executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
  headless: true,
  args: ["--no-sandbox", "--allow-file-access-from-files"],
});
try {
  const page = await browser.newPage();
  const errors = [];
  page.on("pageerror", (e) => errors.push(String(e)));
  await page.goto("file://" + process.argv[2], { waitUntil: "load" });
  const state = () =>
    page.evaluate(() => ({
      time: document.getElementById("time").textContent,
      slider: Number(document.getElementById("slider").value),
      last: Number(document.getElementById("slider").max),
      play: document.getElementById("play").textContent,
      robot: document.querySelector("circle.robot").getAttribute("cx"),
      heading: document.querySelector("line.heading").getAttribute("x2"),
      label: document.querySelector("text.robot-id").getAttribute("transform"),
      fire: document.getElementById("fire").getAttribute("class"),
    }));
  const start = await state();
  await page.evaluate(() => {
    const s = document.getElementById("slider");
    s.value = s.max;
    s.dispatchEvent(new Event("input"));
  });
  const end = await state();
  await page.click("#play");
  const playing = await state();
  await page.click("#play");
  const paused = await state();
  console.log(JSON.stringify({ start, end, playing, paused, errors }));
} finally {
  await browser.close();
}
