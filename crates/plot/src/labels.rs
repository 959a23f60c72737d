//! Where a dot's label goes: beside its dot, inside the plot, over no other label (else the
//! chart puts it in the legend). Sizes are estimated, never measured (measuring text on a
//! canvas forces a page layout).

/// A label's box in backend pixels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct LabelBox {
    pub x0: i32,
    pub y0: i32,
    pub x1: i32,
    pub y1: i32,
}

impl LabelBox {
    pub(crate) fn overlaps(&self, o: &LabelBox) -> bool {
        self.x0 < o.x1 && o.x0 < self.x1 && self.y0 < o.y1 && o.y0 < self.y1
    }
}

/// Width of `text` in pixels at `size_px`, estimated: 0.56 em a character for the sans-serif
/// fonts drawn, combining marks taking no room. Every legend, caption and label is laid out
/// with this estimate instead of plotters' measurement (on a canvas it forces a page layout).
pub(crate) fn text_width_px(text: &str, size_px: f64) -> f64 {
    let n = text.chars().filter(|c| !('\u{300}'..='\u{36f}').contains(c)).count();
    n as f64 * 0.56 * size_px
}

/// A label's size in pixels: [`text_width_px`] wide, 1.25 em a line.
pub(crate) fn label_size(label: &str, font_px: f64) -> (i32, i32) {
    (text_width_px(label, font_px).ceil() as i32, (1.25 * font_px).ceil() as i32)
}

/// The first of four places beside the dot at `(px, py)` (above right, below right, above left,
/// below left) where a label of `size` stays inside `plot` and overlaps none of `placed`.
pub(crate) fn place_label(
    (px, py): (i32, i32),
    (w, h): (i32, i32),
    r: i32,
    (left, top, right, bottom): (i32, i32, i32, i32),
    placed: &[LabelBox],
) -> Option<LabelBox> {
    let candidates = [(px + r, py - r - h), (px + r, py + r), (px - r - w, py - r - h), (px - r - w, py + r)];
    candidates.into_iter().map(|(x0, y0)| LabelBox { x0, y0, x1: x0 + w, y1: y0 + h }).find(|b| {
        b.x0 >= left && b.x1 <= right && b.y0 >= top && b.y1 <= bottom && !placed.iter().any(|p| p.overlaps(b))
    })
}

/// The row (0 at the top) for a vertical marker's label spanning `x0..x1` px: the first of
/// `rows` rows where it clears by `gap` px every label `placed` there (`(row, x0, x1)`), so that
/// close markers (the half car's four modes and its wheelbase nulls) do not overprint; `None`
/// where no row is free (the marker's line is drawn without its label, rather than over
/// another).
pub(crate) fn marker_row(placed: &[(usize, i32, i32)], (x0, x1): (i32, i32), rows: usize, gap: i32) -> Option<usize> {
    (0..rows).find(|&r| !placed.iter().any(|&(pr, a, b)| pr == r && x0 < b + gap && a < x1 + gap))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dot_labels_never_overlap_and_stay_in_the_plot() {
        // Five dots almost on top of each other (the design map's optima can be): each label
        // takes a free place beside its dot or none (then it goes to the legend).
        let plot = (0, 0, 600, 400);
        let size = label_size("road holding best 2017 N·s/m", 11.0);
        let mut placed: Vec<LabelBox> = Vec::new();
        let mut fell_back = 0;
        for k in 0..5 {
            match place_label((300 + 3 * k, 200 + 2 * k), size, 4, plot, &placed) {
                Some(b) => {
                    assert!(b.x0 >= 0 && b.x1 <= 600 && b.y0 >= 0 && b.y1 <= 400, "{b:?}");
                    assert!(placed.iter().all(|p| !p.overlaps(&b)), "{b:?} overlaps");
                    placed.push(b);
                }
                None => fell_back += 1,
            }
        }
        assert_eq!((placed.len(), fell_back), (4, 1), "four places around a point, then the legend");
        // Near the right edge the label goes left of its dot.
        let b = place_label((590, 200), size, 4, plot, &[]).expect("a place");
        assert!(b.x1 <= 590, "{b:?}");
    }

    #[test]
    fn close_marker_labels_take_rows_and_far_ones_share_the_first() {
        // Labels 40 px wide 10 px apart take rows 0, 1, 2; one far to the right row 0 again.
        let mut placed = Vec::new();
        for x0 in [100, 110, 120, 400] {
            let row = marker_row(&placed, (x0, x0 + 40), 4, 4).expect("a row");
            placed.push((row, x0, x0 + 40));
        }
        assert_eq!(placed.iter().map(|p| p.0).collect::<Vec<_>>(), [0, 1, 2, 0]);
        // In any order: no two labels of a row overlap.
        assert_eq!(marker_row(&[(0, 100, 140)], (60, 98), 4, 4), Some(1), "ends within the gap of the next");
        assert_eq!(marker_row(&[(0, 100, 140)], (20, 50), 4, 4), Some(0));
        // More than the rows hold: no row, no label.
        assert_eq!(marker_row(&[(0, 0, 50), (1, 5, 55)], (10, 60), 2, 4), None);
    }
}
