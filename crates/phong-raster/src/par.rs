//! Parallel iteration and the thread pool: rayon's with the `parallel`
//! feature (the default), and without it the same calls run in order on the
//! calling thread.
//!
//! Every parallel step of the frame splits its work into pieces whose
//! boundaries do not depend on the number of threads and combines their
//! results in a fixed order (see the `render` module), so running the pieces
//! one after another on one thread gives the same pixels, bit for bit. The
//! stand-ins below are the subset of rayon's API the crate uses, each
//! forwarding to the sequential `std` iterator of the same name; they exist
//! so that the crate builds without rayon (for `wasm32-unknown-unknown`,
//! which has no threads, or for callers that parallelise around the
//! renderer).

#[cfg(feature = "parallel")]
pub(crate) use rayon::ThreadPool;
#[cfg(feature = "parallel")]
pub(crate) use rayon::prelude;

/// Without threads, a "pool" of any size runs its work on the calling thread.
#[cfg(not(feature = "parallel"))]
#[derive(Debug)]
pub(crate) struct ThreadPool;

#[cfg(not(feature = "parallel"))]
impl ThreadPool {
    /// Runs `f` here and now.
    pub(crate) fn install<R>(&self, f: impl FnOnce() -> R) -> R {
        f()
    }
}

/// Runs `f` on a thread of rayon's global pool (on the calling thread
/// without `parallel`), so that the frame's serial steps and its parallel
/// ones run on the pool's threads alone. Run on the caller's thread
/// instead, the serial steps shared the two vCPUs of the machine the
/// timings were taken on with the pool's two workers, still looking for
/// work after the last parallel step: setup of the 81,920-triangle
/// icosphere took 11.9 ms with rayon's global pool against 6.2 ms in a
/// local pool of two threads, and takes 6.2 ms both ways like this.
pub(crate) fn in_global_pool<R: Send>(f: impl FnOnce() -> R + Send) -> R {
    #[cfg(feature = "parallel")]
    {
        rayon::scope(|_| f())
    }
    #[cfg(not(feature = "parallel"))]
    {
        f()
    }
}

/// A pool of `threads ≥ 1` threads.
///
/// # Errors
/// rayon's message when the pool cannot be built (never without `parallel`).
pub(crate) fn build_pool(threads: usize) -> Result<ThreadPool, String> {
    #[cfg(feature = "parallel")]
    {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .map_err(|e| e.to_string())
    }
    #[cfg(not(feature = "parallel"))]
    {
        let _ = threads;
        Ok(ThreadPool)
    }
}

/// Sequential stand-ins for the rayon traits the crate calls.
#[cfg(not(feature = "parallel"))]
pub(crate) mod prelude {
    use core::slice::{Chunks, ChunksMut, Iter};

    /// rayon's indexed parallel iterator: here any iterator (`enumerate`,
    /// `zip`, `map`, `sum`, `for_each` and `collect` are `Iterator`'s).
    pub(crate) trait IndexedParallelIterator: Iterator + Sized {
        /// A hint for rayon's splitting; nothing to split here.
        fn with_min_len(self, _min: usize) -> Self {
            self
        }
    }

    impl<I: Iterator> IndexedParallelIterator for I {}

    /// `par_iter` on slices: [`slice::iter`].
    pub(crate) trait IntoParallelRefIterator<T> {
        /// The elements in order.
        fn par_iter(&self) -> Iter<'_, T>;
    }

    impl<T> IntoParallelRefIterator<T> for [T] {
        fn par_iter(&self) -> Iter<'_, T> {
            self.iter()
        }
    }

    /// `par_chunks` on slices: [`slice::chunks`].
    pub(crate) trait ParallelSlice<T> {
        /// Chunks of `size` elements (the last may be shorter).
        fn par_chunks(&self, size: usize) -> Chunks<'_, T>;
    }

    impl<T> ParallelSlice<T> for [T] {
        fn par_chunks(&self, size: usize) -> Chunks<'_, T> {
            self.chunks(size)
        }
    }

    /// `into_par_iter` on index ranges: the range itself.
    pub(crate) trait IntoParallelIterator: Iterator + Sized {
        /// The indices in order.
        fn into_par_iter(self) -> Self {
            self
        }
    }

    impl IntoParallelIterator for core::ops::Range<usize> {}

    /// `par_chunks_mut` on slices: [`slice::chunks_mut`].
    pub(crate) trait ParallelSliceMut<T> {
        /// Mutable chunks of `size` elements (the last may be shorter).
        fn par_chunks_mut(&mut self, size: usize) -> ChunksMut<'_, T>;
    }

    impl<T> ParallelSliceMut<T> for [T] {
        fn par_chunks_mut(&mut self, size: usize) -> ChunksMut<'_, T> {
            self.chunks_mut(size)
        }
    }
}
